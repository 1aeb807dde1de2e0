#pragma once
// libav* error codes as text.

extern "C" {
#include <libavutil/error.h>
}

#include <string>

namespace castor::render::detail {

inline std::string avErrorText(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

}  // namespace castor::render::detail
