#include <fmt/format.h>

#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/core/types.hpp>

namespace bdpgo {
namespace {

constexpr EnumNames<EdgeKind, 3> kEdgeKindNames = {{
    {EdgeKind::kOdometry, "odometry"},
    {EdgeKind::kLoopClosure, "loop"},
    {EdgeKind::kAdditional, "additional"},
}};

}  // namespace

std::string KeyframeId::ToString() const { return fmt::format("r{}:{}", robot(), sequence()); }

const char* ToString(EdgeKind kind) { return NameOf(kEdgeKindNames, kind); }

bool FromString(std::string_view name, EdgeKind* kind) {
  return ValueOf(kEdgeKindNames, name, kind);
}

}  // namespace bdpgo
