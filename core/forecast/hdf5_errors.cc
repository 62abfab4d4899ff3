#include "core/forecast/hdf5_errors.h"

#include <mutex>

#include <hdf5.h>
#include <netcdf.h>

namespace zermelo::core {
namespace {

thread_local bool installed = false;
thread_local std::string last_error;

herr_t KeepInnermost(unsigned depth, const H5E_error2_t* error, void* /*client_data*/) {
  // Walking upward, the first entry (depth 0) is the most specific one: the actual cause.
  if (depth == 0 && error != nullptr && error->desc != nullptr) last_error = error->desc;
  return 0;
}

herr_t Keep(hid_t stack, void* /*client_data*/) {
  H5Ewalk2(stack, H5E_WALK_UPWARD, KeepInnermost, nullptr);
  return 0;
}

}  // namespace

void CaptureHdf5Errors() {
  // netCDF-C sets HDF5's handler to none when it initialises: do that first, so that its setting
  // does not later replace ours on this thread.
  static std::once_flag initialised;
  std::call_once(initialised, [] { nc_initialize(); });
  last_error.clear();
  if (installed) return;
  H5Eset_auto2(H5E_DEFAULT, Keep, nullptr);
  installed = true;
}

std::string LastHdf5Error() {
  return last_error;
}

}  // namespace zermelo::core
