#include <bdpgo/core/enum_names.hpp>
#include <bdpgo/io/generators.hpp>

#include "io/generators/synthesis.hpp"

namespace bdpgo::io {
namespace {

constexpr EnumNames<GeneratorType, 4> kGeneratorNames = {{
    {GeneratorType::kGrid3d, "grid3d"},
    {GeneratorType::kTorus, "torus"},
    {GeneratorType::kSphere, "sphere"},
    {GeneratorType::kManhattan2d, "manhattan2d"},
}};

}  // namespace

Status MeasurementNoise::Validate() const {
  BDPGO_RETURN_IF_ERROR(detail::CheckRange("translation_stddev", translation_stddev, 1e-12, 1e6));
  return detail::CheckRange("rotation_stddev", rotation_stddev, 1e-12, 3.0);
}

const char* ToString(GeneratorType type) { return NameOf(kGeneratorNames, type); }

bool FromString(std::string_view name, GeneratorType* type) {
  return ValueOf(kGeneratorNames, name, type);
}

std::vector<std::string> GeneratorNames() { return AllNames(kGeneratorNames); }

}  // namespace bdpgo::io
