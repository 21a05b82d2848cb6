#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <bdpgo/net_lcm/lcm_transport.hpp>

namespace bdpgo::net_lcm {
namespace {

constexpr std::size_t kLoggedRejections = 10;

bool IsFrontEndKind(WireKind kind) {
  return kind == WireKind::kFrontEndKeyframe || kind == WireKind::kFrontEndEnd;
}

}  // namespace

template <int D>
LcmTransport<D>::LcmTransport(std::unique_ptr<LcmLink> link) : link_(std::move(link)) {
  BDPGO_ASSERT(link_ && link_->options().role == kAgentRole, "an agent's link");
}

template <int D>
void LcmTransport<D>::Send(const swarm::Message<D>& message) {
  BDPGO_ASSERT(message.sender == link_->options().robot, "an agent sends as itself");
  link_->Publish(KindOf<D>(message.payload), message.target, EncodePayload<D>(message.payload));
}

template <int D>
Inbox<D> LcmTransport<D>::Take(std::chrono::milliseconds wait) {
  Inbox<D> inbox;
  for (Delivery& delivery : link_->Take(wait)) Sort(std::move(delivery), &inbox);
  return inbox;
}

template <int D>
void LcmTransport<D>::Sort(Delivery delivery, Inbox<D>* inbox) {
  const bool from_front_end = delivery.role == kFrontEndRole;
  if (from_front_end != IsFrontEndKind(delivery.kind) ||
      (from_front_end && delivery.sender != link_->options().robot)) {
    return Reject(delivery,
                  fmt::format("a {} message from the {} of robot {}",
                              ChannelSuffix(delivery.kind),
                              from_front_end ? "front end" : "agent",
                              delivery.sender));
  }
  if (delivery.kind == WireKind::kFrontEndKeyframe) {
    Result<FrontEndKeyframe<D>> keyframe = DecodeFrontEndKeyframe<D>(delivery.bytes);
    if (!keyframe.ok()) return Reject(delivery, keyframe.status().message());
    inbox->keyframes.push_back(std::move(*keyframe));
    return;
  }
  if (delivery.kind == WireKind::kFrontEndEnd) {
    Result<FrontEndEnd> end = DecodeFrontEndEnd(delivery.bytes);
    if (!end.ok()) return Reject(delivery, end.status().message());
    inbox->end = *end;
    return;
  }
  Result<swarm::Payload<D>> payload = DecodePayload<D>(delivery.kind, delivery.bytes);
  if (!payload.ok()) return Reject(delivery, payload.status().message());
  inbox->messages.push_back(
      swarm::Message<D>{delivery.sender, delivery.target, std::move(*payload)});
}

template <int D>
void LcmTransport<D>::Reject(const Delivery& delivery, const std::string& why) {
  if (++rejected_payloads_ <= kLoggedRejections)
    spdlog::warn("robot {}: dropped a message from robot {}: {}",
                 link_->options().robot,
                 delivery.sender,
                 why);
}

template class LcmTransport<2>;
template class LcmTransport<3>;

}  // namespace bdpgo::net_lcm
