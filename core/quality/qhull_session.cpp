// One qhull run made safe (qhull_session.h): the session's message capture and the guarded run.
#include "core/quality/qhull_session.h"

#include <csetjmp>
#include <cstdlib>

namespace semgrasp::hull {

Session::Session() : qh_(std::make_unique<qhT>()) {
  err_ = open_memstream(&text_, &size_);
  if (err_ == nullptr) err_ = std::fopen("/dev/null", "w");
  qh_zero(qh(), err_);  // also qh_meminit
  qh_initqhull_start(qh(), nullptr, nullptr, err_);
}

Session::~Session() {
  qh_freeqhull(qh(), !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh(), &curlong, &totlong);
  if (err_ != nullptr) std::fclose(err_);
  std::free(text_);
}

std::string Session::firstMessageLine() {
  std::fflush(err_);
  if (text_ == nullptr || size_ == 0) return "unknown error";
  const std::string all(text_, size_);
  return all.substr(0, all.find('\n'));
}

int runGuarded(qhT* qh, Body body, void* context) {
  const int code = setjmp(qh->errexit);
  if (code == 0) {
    qh->NOerrexit = False;
    body(qh, context);
  }
  qh->NOerrexit = True;
  return code;
}

}  // namespace semgrasp::hull
