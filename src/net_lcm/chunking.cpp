#include <algorithm>

#include <fmt/format.h>

#include <bdpgo/net_lcm/chunking.hpp>

namespace bdpgo::net_lcm {

std::vector<std::span<const std::uint8_t>> SplitIntoChunks(std::span<const std::uint8_t> message,
                                                           std::size_t chunk_bytes) {
  BDPGO_ASSERT(chunk_bytes > 0, "chunks hold at least one byte");
  std::vector<std::span<const std::uint8_t>> chunks;
  for (std::size_t offset = 0; offset < message.size(); offset += chunk_bytes)
    chunks.push_back(message.subspan(offset, std::min(chunk_bytes, message.size() - offset)));
  if (chunks.empty()) chunks.push_back(message);
  return chunks;
}

Status ReassemblyOptions::Validate() const {
  if (!(nack_delay_s > 0.0)) return Status::InvalidArgument("nack delay: must be > 0 s");
  if (max_nack_rounds < 1) return Status::InvalidArgument("NACK rounds: must be ≥ 1");
  if (!(give_up_s > nack_delay_s))
    return Status::InvalidArgument("reassembly give-up time: must exceed the NACK delay");
  if (max_message_bytes == 0 || max_pending_bytes < max_message_bytes)
    return Status::InvalidArgument("reassembly limits: pending bytes must hold one message");
  return Status::Ok();
}

Status Reassembler::Check(const Chunk& chunk, const Pending* pending) const {
  if (chunk.count == 0 || chunk.index >= chunk.count)
    return Status::InvalidArgument(fmt::format("chunk {} of {}", chunk.index, chunk.count));
  if (chunk.message_size > options_.max_message_bytes) {
    return Status::InvalidArgument(fmt::format("a message of {} bytes, over the limit of {}",
                                               chunk.message_size,
                                               options_.max_message_bytes));
  }
  if (chunk.data.size() > chunk.message_size)
    return Status::InvalidArgument("a chunk larger than its message");
  if (chunk.count > chunk.message_size / kMinChunkBytes + 1) {
    return Status::InvalidArgument(
        fmt::format("{} chunks for {} bytes: chunks hold {} bytes at least",
                    chunk.count,
                    chunk.message_size,
                    kMinChunkBytes));
  }
  if (pending &&
      (pending->chunks.size() != chunk.count || pending->message_size != chunk.message_size))
    return Status::InvalidArgument("a chunk whose count or size differs from its message's");
  return Status::Ok();
}

Result<std::optional<std::vector<std::uint8_t>>> Reassembler::Add(const MessageKey& key,
                                                                  const Chunk& chunk,
                                                                  double now) {
  ExpireCompleted(now);
  if (completed_.contains(key)) {
    ++statistics_.duplicates;
    return MaybeMessage();
  }
  auto it = pending_.find(key);
  if (Status s = Check(chunk, it == pending_.end() ? nullptr : &it->second); !s.ok()) {
    ++statistics_.rejected;
    return s;
  }
  if (it == pending_.end()) {
    Result<PendingIt> started = Start(key, chunk, now);
    if (!started.ok()) return started.status();
    it = *started;
  }
  Pending& p = it->second;
  p.last_activity = now;
  if (p.received[chunk.index]) {
    ++statistics_.duplicates;
    return MaybeMessage();
  }
  BDPGO_RETURN_IF_ERROR(Store(chunk, &p));
  if (p.missing > 0) {
    // Chunks go out in order, and so do the answers to a NACK: with the last one asked for
    // here, the gaps left are losses. Ask at once rather than after a silence.
    if (chunk.index == p.last_asked) p.last_activity = now - options_.nack_delay_s;
    return MaybeMessage();
  }
  Result<std::vector<std::uint8_t>> message = Finish(it, key, now);
  if (!message.ok()) return message.status();
  return MaybeMessage(std::move(*message));
}

Result<Reassembler::PendingIt> Reassembler::Start(const MessageKey& key,
                                                  const Chunk& chunk,
                                                  double now) {
  if (pending_bytes_ + chunk.message_size > options_.max_pending_bytes) {
    ++statistics_.rejected;
    return Status::FailedPrecondition(
        fmt::format("{} bytes of unfinished messages already", pending_bytes_));
  }
  Pending fresh;
  fresh.message_size = chunk.message_size;
  fresh.chunks.resize(chunk.count);
  fresh.received.assign(chunk.count, false);
  fresh.missing = chunk.count;
  fresh.last_asked = chunk.count - 1;
  fresh.started = now;
  pending_bytes_ += chunk.message_size;
  return pending_.emplace(key, std::move(fresh)).first;
}

Status Reassembler::Store(const Chunk& chunk, Pending* pending) {
  if (pending->bytes + chunk.data.size() > pending->message_size) {
    ++statistics_.rejected;
    return Status::InvalidArgument("chunks that add up to more than their message");
  }
  pending->received[chunk.index] = true;
  pending->chunks[chunk.index].assign(chunk.data.begin(), chunk.data.end());
  pending->bytes += chunk.data.size();
  --pending->missing;
  return Status::Ok();
}

Result<std::vector<std::uint8_t>> Reassembler::Finish(PendingIt it,
                                                      const MessageKey& key,
                                                      double now) {
  const Pending& p = it->second;
  if (p.bytes != p.message_size) {
    ++statistics_.rejected;
    Forget(it);
    return Status::InvalidArgument("chunks that add up to less than their message");
  }
  std::vector<std::uint8_t> message;
  message.reserve(p.message_size);
  for (const auto& part : p.chunks) message.insert(message.end(), part.begin(), part.end());
  Forget(it);
  completed_.emplace(key, now);
  completed_order_.emplace_back(now, key);
  ++statistics_.completed;
  return message;
}

std::vector<Nack> Reassembler::DueNacks(double now) {
  std::vector<Nack> nacks;
  for (auto it = pending_.begin(); it != pending_.end();) {
    Pending& p = it->second;
    const auto current = it++;
    if (now - p.started > options_.give_up_s || p.nack_rounds >= options_.max_nack_rounds) {
      ++statistics_.abandoned;
      Forget(current);
      continue;
    }
    if (now - p.last_activity < options_.nack_delay_s) continue;
    Nack nack{current->first.sender,
              current->first.role,
              current->first.incarnation,
              current->first.message_id,
              {}};
    for (std::uint32_t i = 0; i < p.received.size(); ++i) {
      if (!p.received[i]) nack.missing.push_back(i);
    }
    p.last_activity = now;  // the next round waits for the answer, or another delay
    p.last_asked = nack.missing.back();
    ++p.nack_rounds;
    ++statistics_.nacks;
    nacks.push_back(std::move(nack));
  }
  return nacks;
}

void Reassembler::Forget(std::map<MessageKey, Pending>::iterator it) {
  pending_bytes_ -= it->second.message_size;
  pending_.erase(it);
}

void Reassembler::ExpireCompleted(double now) {
  while (!completed_order_.empty() && now - completed_order_.front().first > options_.give_up_s) {
    completed_.erase(completed_order_.front().second);
    completed_order_.pop_front();
  }
}

void Outbox::Keep(std::uint64_t message_id, Entry entry) {
  const double now = entry.at;
  bytes_ += entry.message.size();
  kept_[message_id] = std::move(entry);
  Expire(now);
}

const Outbox::Entry* Outbox::Find(std::uint64_t message_id) const {
  const auto it = kept_.find(message_id);
  return it == kept_.end() ? nullptr : &it->second;
}

void Outbox::Expire(double now) {
  while (!kept_.empty() && (bytes_ > max_bytes_ || now - kept_.begin()->second.at > retain_s_)) {
    bytes_ -= kept_.begin()->second.message.size();
    kept_.erase(kept_.begin());
  }
}

}  // namespace bdpgo::net_lcm
