#pragma once
// Internal to core/quality (includes qhull's C headers; not a public header): one qhull run made
// safe. qhull reports errors by longjmp to a setjmp in runGuarded, so the code qhull may jump
// across (the *Body functions of lazy_hull.cpp and wrench_hull.cpp) holds only plain data: every
// buffer is owned by the caller, outside the jump.
//
// Why the C library and not orgQhull::Qhull: libqhullcpp 2020.2's headers do not compile as
// C++20 (template-id constructors, e.g. QhullLinkedList<T>(...)), and the C interface lets the
// lazy search drive qh_addpoint itself.
#include <cstdio>
#include <memory>
#include <string>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace semgrasp::hull {

// One qhull instance with its messages captured in memory (never printed).
class Session {
 public:
  Session();
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  qhT* qh() { return qh_.get(); }
  std::string firstMessageLine();

 private:
  std::unique_ptr<qhT> qh_;
  FILE* err_ = nullptr;
  char* text_ = nullptr;
  size_t size_ = 0;
};

using Body = void (*)(qhT*, void*);

// Runs body(qh, context) where qhull may jump out of it; returns qhull's exit code (0: no error).
int runGuarded(qhT* qh, Body body, void* context);

}  // namespace semgrasp::hull
