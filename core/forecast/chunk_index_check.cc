#include "core/forecast/chunk_index_check.h"

#include <array>
#include <cstddef>

namespace zermelo::core {
namespace {

struct Walk {
  std::uint64_t file_bytes = 0;
  std::string reason;
};

// Closes an HDF5 object with its own close function at scope exit.
class Held {
 public:
  Held(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Held(const Held&) = delete;
  Held& operator=(const Held&) = delete;
  ~Held() {
    if (id_ >= 0) close_(id_);
  }
  [[nodiscard]] hid_t get() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

std::string Named(const char* name) {
  return std::string("variable '") + name + "': ";
}

// One dataset's verdict; empty when it passes. Links that are not datasets are skipped.
std::string CheckDataset(hid_t group, const char* name, std::uint64_t file_bytes) {
  H5O_info_t info{};
  if (H5Oget_info_by_name2(group, name, &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0) {
    return Named(name) + "HDF5 cannot read its object header";
  }
  if (info.type != H5O_TYPE_DATASET) return {};
  const Held dataset(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose);
  if (dataset.get() < 0) return Named(name) + "HDF5 cannot open it";
  const Held plist(H5Dget_create_plist(dataset.get()), H5Pclose);
  if (plist.get() < 0) return Named(name) + "HDF5 cannot read its creation properties";
  if (H5Pget_layout(plist.get()) != H5D_CHUNKED) return {};
  std::array<hsize_t, H5S_MAX_RANK> dims{};
  const int rank = H5Pget_chunk(plist.get(), static_cast<int>(dims.size()), dims.data());
  const Held type(H5Dget_type(dataset.get()), H5Tclose);
  if (rank < 0 || type.get() < 0) return Named(name) + "HDF5 cannot read its chunk shape";
  // Multiplied with a check at each step: a damaged header may declare any size.
  std::uint64_t chunk = H5Tget_size(type.get());
  for (int d = 0; d < rank && chunk <= kMaxChunkBytes; ++d) {
    const hsize_t extent = dims[static_cast<std::size_t>(d)];
    chunk = extent == 0 || chunk <= kMaxChunkBytes / extent ? chunk * extent : kMaxChunkBytes + 1;
  }
  if (chunk > kMaxChunkBytes) {
    return Named(name) + "its chunks declare more than " + std::to_string(kMaxChunkBytes) +
           " bytes each";
  }
  const hsize_t stored = H5Dget_storage_size(dataset.get());
  if (stored > file_bytes) {
    return Named(name) + "its chunks claim " + std::to_string(stored) +
           " bytes, more than the file's " + std::to_string(file_bytes);
  }
  return {};
}

herr_t Visit(hid_t group, const char* name, const H5L_info_t* /*info*/, void* data) {
  auto& walk = *static_cast<Walk*>(data);
  walk.reason = CheckDataset(group, name, walk.file_bytes);
  return walk.reason.empty() ? 0 : 1;  // a positive value ends the iteration
}

}  // namespace

std::string CheckChunkIndex(hid_t file, std::uint64_t file_bytes) {
  Walk walk;
  walk.file_bytes = file_bytes;
  hsize_t index = 0;
  if (H5Literate(file, H5_INDEX_NAME, H5_ITER_NATIVE, &index, Visit, &walk) < 0) {
    return walk.reason.empty() ? "HDF5 cannot list the root group" : walk.reason;
  }
  return walk.reason;
}

}  // namespace zermelo::core
