#include "pipeline/ingest/gdal_session.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <gdal.h>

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
    CPLSetErrorHandler(capture_error);
    GDALAllRegister();
  });
}

std::string take_gdal_error() {
  std::string message;
  message.swap(t_last_error);
  return message;
}

}  // namespace fvss::pipeline
