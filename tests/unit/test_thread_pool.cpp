// Core's parallel work (thread_pool.h): a WorkCounter fed by several threads reports only growing
// counts, capped at its total; a false answer cancels it, and its last report counts the work
// actually done; parallelFor rethrows a worker's exception rather than Cancelled.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "core/common/error.h"
#include "core/common/thread_pool.h"

using namespace semgrasp;

namespace {

TEST(WorkCounter, ReportsOnlyGrowingCountsCappedAtTheTotal) {
  std::vector<size_t> reports;  // written under the counter's lock
  WorkCounter work(1000, [&](size_t done, size_t total) {
    EXPECT_EQ(total, 1000u);
    reports.push_back(done);
    return true;
  });
  // 4 x 300 adds: more than the total, from 4 threads at once.
  parallelFor(4, 4, [&](size_t, int) {
    for (int k = 0; k < 300; ++k) work.add();
  });
  ASSERT_FALSE(reports.empty());
  for (size_t i = 1; i < reports.size(); ++i) EXPECT_GT(reports[i], reports[i - 1]) << i;
  EXPECT_EQ(reports.back(), 1000u);
  EXPECT_FALSE(work.cancelled());
  EXPECT_NO_THROW(work.throwIfCancelled());
}

TEST(WorkCounter, AFalseAnswerCancelsAndTheLastReportCountsTheWorkDone) {
  size_t calls = 0, last = 0;
  WorkCounter work(100, [&](size_t done, size_t) {
    ++calls;
    last = done;
    return done < 10;
  });
  for (int k = 0; k < 10; ++k) work.add();
  EXPECT_TRUE(work.cancelled());
  EXPECT_EQ(calls, 10u);
  work.add(5);  // work already under way when the cancel came: counted, not reported
  EXPECT_EQ(calls, 10u);
  EXPECT_THROW(work.throwIfCancelled(), Cancelled);
  EXPECT_EQ(calls, 11u);
  EXPECT_EQ(last, 15u);
}

TEST(WorkCounter, WithoutProgressItOnlyCounts) {
  WorkCounter work(3, {});
  work.add(7);
  EXPECT_FALSE(work.cancelled());
  EXPECT_NO_THROW(work.throwIfCancelled());
  work.cancel();
  EXPECT_THROW(work.throwIfCancelled(), Cancelled);
}

TEST(ParallelFor, RethrowsAWorkersExceptionAndCancelsOnAFalseAnswer) {
  EXPECT_THROW(parallelFor(50, 2, [](size_t i, int) {
    if (i == 7) throw std::runtime_error("item 7");
  }), std::runtime_error);
  std::atomic<size_t> ran{0};
  EXPECT_THROW(parallelFor(1000, 2, [&](size_t, int) { ++ran; }, [](size_t done, size_t) { return done < 20; }), Cancelled);
  EXPECT_LT(ran.load(), 1000u);
}

}  // namespace
