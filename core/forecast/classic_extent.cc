#include "core/forecast/classic_extent.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <optional>
#include <system_error>
#include <vector>

#include "core/common/status_macros.h"

namespace zermelo::core {
namespace {

// Tags and limits from the netCDF classic format specification (big-endian throughout).
constexpr std::uint32_t kTagDimension = 0x0A;
constexpr std::uint32_t kTagVariable = 0x0B;
constexpr std::uint32_t kTagAttribute = 0x0C;
constexpr std::uint64_t kStreaming32 = 0xFFFFFFFFULL;
constexpr std::uint64_t kStreaming64 = ~std::uint64_t{0};

// Bytes per value of netCDF types 1 (NC_BYTE) to 11 (NC_UINT64); 0 for anything else.
std::uint64_t TypeSize(std::uint32_t type) {
  static constexpr std::array<std::uint64_t, 12> kSizes = {0, 1, 1, 2, 4, 4, 8, 1, 2, 4, 8, 8};
  return type < kSizes.size() ? kSizes.at(type) : 0;
}

std::uint64_t Padded(std::uint64_t bytes) {
  return (bytes + 3) / 4 * 4;
}

// a * b, or nullopt on overflow.
std::optional<std::uint64_t> Multiply(std::uint64_t a, std::uint64_t b) {
  std::uint64_t product = 0;
  if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
  return product;
}

class HeaderReader {
 public:
  HeaderReader(std::istream& in, int version) : in_(in), version_(version) {}

  bool ok() const { return ok_; }
  std::uint64_t Fixed(int bytes) {
    std::uint64_t value = 0;
    for (int i = 0; i < bytes; ++i) {
      const int c = in_.get();
      if (c == std::char_traits<char>::eof()) {
        ok_ = false;
        return 0;
      }
      value = (value << 8U) | static_cast<std::uint64_t>(c);
    }
    return value;
  }
  std::uint32_t Int() { return static_cast<std::uint32_t>(Fixed(4)); }
  // NON_NEG: 4 bytes, 8 in CDF-5.
  std::uint64_t Count() { return Fixed(version_ == 5 ? 8 : 4); }
  // OFFSET: 4 bytes in CDF-1, 8 in CDF-2 and CDF-5.
  std::uint64_t Offset() { return Fixed(version_ == 1 ? 4 : 8); }
  void Skip(std::uint64_t bytes) {
    if (!ok_) return;
    in_.seekg(static_cast<std::streamoff>(bytes), std::ios::cur);
    // A seek past the end succeeds; the next read fails, which is what marks the header short.
    if (!in_) ok_ = false;
  }
  void SkipName() { Skip(Padded(Count())); }
  // A list's element count after its tag, or 0 for ABSENT; `ok_` false for a wrong tag.
  std::uint64_t List(std::uint32_t tag) {
    const std::uint32_t found = Int();
    const std::uint64_t n = Count();
    if (found != tag && !(found == 0 && n == 0)) ok_ = false;
    return ok_ ? n : 0;
  }
  void SkipAttributes() {
    const std::uint64_t n = List(kTagAttribute);
    for (std::uint64_t i = 0; ok_ && i < n; ++i) {
      SkipName();
      const std::uint64_t size = TypeSize(Int());
      const std::optional<std::uint64_t> bytes = Multiply(Count(), size);
      if (size == 0 || !bytes) ok_ = false;
      if (ok_) Skip(Padded(*bytes));
    }
  }

 private:
  std::istream& in_;
  int version_;
  bool ok_ = true;
};

struct Variable {
  bool record = false;
  std::uint64_t bytes = 0;  // one record's worth for record variables
  std::uint64_t begin = 0;
};

}  // namespace

Result<std::uint64_t> ClassicDataEnd(std::istream& in, const std::string& name) {
  const Status bad = InvalidArgument(name +
                                     ": cannot open as netCDF (not a netCDF file, truncated or "
                                     "unreadable): its classic header does not parse");
  std::array<char, 4> magic{};
  if (!in.read(magic.data(), magic.size()) || magic[0] != 'C' || magic[1] != 'D' ||
      magic[2] != 'F' || (magic[3] != 1 && magic[3] != 2 && magic[3] != 5)) {
    return bad;
  }
  const int version = static_cast<unsigned char>(magic[3]);
  HeaderReader header(in, version);
  const std::uint64_t numrecs = header.Count();
  const bool streaming = numrecs == (version == 5 ? kStreaming64 : kStreaming32);
  std::vector<std::uint64_t> dim_lengths;
  const std::uint64_t n_dims = header.List(kTagDimension);
  for (std::uint64_t i = 0; header.ok() && i < n_dims; ++i) {
    header.SkipName();
    dim_lengths.push_back(header.Count());  // 0: the record (unlimited) dimension
  }
  header.SkipAttributes();
  std::vector<Variable> variables;
  const std::uint64_t n_vars = header.List(kTagVariable);
  for (std::uint64_t i = 0; header.ok() && i < n_vars; ++i) {
    header.SkipName();
    Variable var;
    std::optional<std::uint64_t> values = 1;
    const std::uint64_t rank = header.Count();
    for (std::uint64_t d = 0; header.ok() && d < rank; ++d) {
      const std::uint64_t dim = header.Count();
      if (dim >= dim_lengths.size()) return bad;
      if (dim_lengths[dim] == 0) {
        if (d != 0) return bad;  // only the first dimension may be the record one
        var.record = true;
      } else if (values) {
        values = Multiply(*values, dim_lengths[dim]);
      }
    }
    header.SkipAttributes();
    const std::uint64_t size = TypeSize(header.Int());
    header.Count();  // vsize: 32 bits cannot hold a large variable's size, so it is recomputed
    var.begin = header.Offset();
    if (!header.ok() || size == 0 || !values) return bad;
    const std::optional<std::uint64_t> bytes = Multiply(*values, size);
    if (!bytes) return bad;
    var.bytes = *bytes;
    variables.push_back(var);
  }
  if (!header.ok()) return bad;
  const auto n_record =
      std::count_if(variables.begin(), variables.end(), [](const Variable& v) { return v.record; });
  // One record variable: records follow each other unpadded (the format's one exception).
  std::uint64_t recsize = 0;
  for (const Variable& var : variables) {
    if (var.record) recsize += n_record == 1 ? var.bytes : Padded(var.bytes);
  }
  std::uint64_t end = 0;
  for (const Variable& var : variables) {
    std::uint64_t var_end = 0;
    if (__builtin_add_overflow(var.begin, var.bytes, &var_end)) return bad;
    if (var.record) {
      if (streaming || numrecs == 0) continue;
      const std::optional<std::uint64_t> before = Multiply(numrecs - 1, recsize);
      if (!before || __builtin_add_overflow(var_end, *before, &var_end)) return bad;
    }
    end = std::max(end, var_end);
  }
  return end;
}

Status CheckClassicFileSize(const std::string& path, const std::string& name) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InvalidArgument(name + ": cannot be read");
  ASSIGN_OR_RETURN(const std::uint64_t needed, ClassicDataEnd(in, name));
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return InvalidArgument(name + ": cannot tell its size (" + error.message() + ")");
  if (size < needed) {
    return InvalidArgument(name + ": truncated: its header declares data up to byte " +
                           std::to_string(needed) + " but the file has " + std::to_string(size) +
                           " bytes (" + std::to_string(needed - size) +
                           " missing); netCDF-C would read the missing values as zeros");
  }
  return OkStatus();
}

}  // namespace zermelo::core
