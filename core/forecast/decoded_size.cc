#include "core/forecast/decoded_size.h"

#include <cstdint>
#include <string>
#include <vector>

namespace zermelo::core {
namespace {

std::optional<std::size_t> Multiply(std::size_t a, std::size_t b) {
  std::size_t product = 0;
  if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
  return product;
}

std::optional<std::size_t> Add(std::optional<std::size_t> a, std::optional<std::size_t> b) {
  std::size_t sum = 0;
  if (!a || !b || __builtin_add_overflow(*a, *b, &sum)) return std::nullopt;
  return sum;
}

std::optional<std::size_t> Multiply(std::optional<std::size_t> a, std::size_t b) {
  return a ? Multiply(*a, b) : std::nullopt;
}

// "1.5 GiB (1610612736 bytes)".
std::string Bytes(std::size_t bytes) {
  const double gib = static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0);
  const double mib = static_cast<double>(bytes) / (1024.0 * 1024.0);
  std::string text = gib >= 1.0 ? std::to_string(gib) : std::to_string(mib);
  text = text.substr(0, text.find('.') + 2);  // one decimal, truncated
  return text + (gib >= 1.0 ? " GiB" : " MiB") + " (" + std::to_string(bytes) + " bytes)";
}

}  // namespace

std::optional<std::size_t> DecodedBytes(const GridShape& shape) {
  const std::optional<std::size_t> cells = Multiply(shape.n_y, shape.n_x);
  const std::optional<std::size_t> levels = Multiply(cells, shape.n_depth);
  const std::optional<std::size_t> points = Multiply(levels, shape.n_time);
  const std::optional<std::size_t> velocity = Multiply(points, 2 * sizeof(float));
  const std::optional<std::size_t> positions =
      shape.curvilinear ? Multiply(cells, 2 * sizeof(double))
                        : Multiply(Add(shape.n_y, shape.n_x), sizeof(double));
  const std::optional<std::size_t> axes =
      Multiply(Add(shape.n_time, shape.n_depth), sizeof(double));
  return Add(Add(velocity, levels), Add(positions, axes));
}

Status CheckAxisLengths(const NcFile& file, int varid) {
  for (const int dim : file.VariableDims(varid)) {
    const std::size_t length = file.DimLength(dim);
    if (length > kMaxAxisPoints) {
      return file.Error("dimension '" + file.DimName(dim) + "' of '" + file.VariableName(varid) +
                        "' has " + std::to_string(length) + " points, more than the " +
                        std::to_string(kMaxAxisPoints) + " a forecast axis may have");
    }
  }
  return OkStatus();
}

Status CheckDecodedBytes(const NcFile& file, const GridShape& shape, std::size_t max_bytes) {
  const std::optional<std::size_t> bytes = DecodedBytes(shape);
  if (bytes && (max_bytes == 0 || *bytes <= max_bytes)) return OkStatus();
  const std::string grid = std::to_string(shape.n_time) + " times x " +
                           std::to_string(shape.n_depth) + " levels x " +
                           std::to_string(shape.n_y) + " x " + std::to_string(shape.n_x) + " cells";
  if (!bytes) {
    return ResourceExhausted(file.name() + ": its grid (" + grid +
                             ") is too large to count in memory");
  }
  return ResourceExhausted(file.name() + ": its grid (" + grid + ") would take " + Bytes(*bytes) +
                           " in memory, more than the " + Bytes(max_bytes) +
                           " the forecast cache may hold; refused before reading it");
}

}  // namespace zermelo::core
