#include "pipeline/ingest/gdal_session.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>
#include <gdal_priv.h>

#include <filesystem>
#include <mutex>

namespace fvss::pipeline {
namespace {

thread_local std::string t_last_error;

void CPL_STDCALL capture_error(CPLErr severity, CPLErrorNum, const char* message) {
  if (severity >= CE_Failure) t_last_error = message ? message : "unknown GDAL error";
}

}  // namespace

void ensure_gdal_ready() {
  static std::once_flag once;
  std::call_once(once, [] {
    CPLSetConfigOption("GDAL_PAM_ENABLED", "NO");
    if (CPLGetConfigOption("GDAL_CACHEMAX", nullptr) == nullptr) GDALSetCacheMax64(kGdalCacheBytes);
    CPLSetErrorHandler(capture_error);
    GDALAllRegister();
  });
}

std::string take_gdal_error() {
  std::string message;
  message.swap(t_last_error);
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  return message;
}

void DatasetCloser::operator()(GDALDataset* ds) const { GDALClose(ds); }

Result<DatasetPtr> open_raster(const std::string& path) {
  ensure_gdal_ready();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Error{path + ": no such file"};
  DatasetPtr ds(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) {
    const std::string why = take_gdal_error();
    return Error{path + ": not a raster GDAL can read" + (why.empty() ? "" : " (" + why + ")")};
  }
  if (ds->GetRasterCount() < 1) return Error{path + ": the file has no raster band"};
  return ds;
}

}  // namespace fvss::pipeline
