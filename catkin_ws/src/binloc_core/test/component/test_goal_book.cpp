// The goal bookkeeping of a front end: who ended each Localize instance, as its client is told.
#include <gtest/gtest.h>

#include "binloc/component/goal_book.h"

using namespace binloc::component;

namespace {
ActivityEvent ended(std::uint32_t instance, ActivityEnd end) {
  ActivityEvent e;
  e.instance = instance;
  e.end = end;
  return e;
}
using Book = GoalBook<std::string>;  // a client's handle: any copyable, comparable value
}  // namespace

TEST(GoalBook, ANewerGoalInterruptsTheRunningOneAndItsResultSaysSo) {
  Book book;
  book.accept(1, "first");
  book.accept(2, "second");
  std::string handle;
  GoalOutcome outcome;
  ASSERT_TRUE(book.finish(ended(1, ActivityEnd::kInterrupted), handle, outcome));
  EXPECT_EQ(handle, "first");
  EXPECT_EQ(outcome.verdict, GoalOutcome::Verdict::kCanceled);
  EXPECT_EQ(outcome.text, "interrupted by goal 2");
  EXPECT_EQ(outcome.detail, "interrupted by goal 2");
  EXPECT_EQ(book.find(1), nullptr);
  ASSERT_NE(book.find(2), nullptr);
  EXPECT_EQ(*book.find(2), "second");
  EXPECT_FALSE(book.finish(ended(1, ActivityEnd::kInterrupted), handle, outcome)) << "reported twice";
}

TEST(GoalBook, ACancelMarksOnlyTheInstancesOfThatHandle) {
  Book book;
  book.accept(3, "a");
  EXPECT_TRUE(book.cancel("b").empty());
  EXPECT_EQ(book.cancel("a"), std::vector<std::uint32_t>{3});
  std::string handle;
  GoalOutcome outcome;
  ASSERT_TRUE(book.finish(ended(3, ActivityEnd::kInterrupted), handle, outcome));
  EXPECT_EQ(outcome.text, "cancelled");
}

TEST(GoalBook, StopInterruptsEveryBookedGoal) {
  Book book;
  book.accept(4, "a");
  book.stopAll();
  std::string handle;
  GoalOutcome outcome;
  ASSERT_TRUE(book.finish(ended(4, ActivityEnd::kInterrupted), handle, outcome));
  EXPECT_EQ(outcome.text, "interrupted by Stop");
}

TEST(GoalBook, SuccessAndFailureAreReportedWithTheExceptionAndUnknownInstancesAreNotOurs) {
  Book book;
  book.accept(5, "a");
  book.accept(6, "b");
  ActivityEvent failed = ended(5, ActivityEnd::kFailed);
  failed.exception.raise(ExceptionCode::kNoAudio, "no audio for 0.6 s");
  std::string handle;
  GoalOutcome outcome;
  ASSERT_TRUE(book.finish(failed, handle, outcome));
  EXPECT_EQ(outcome.verdict, GoalOutcome::Verdict::kAborted);
  EXPECT_EQ(outcome.text, "e_no_audio: no audio for 0.6 s");
  EXPECT_EQ(outcome.detail, "no audio for 0.6 s");
  ASSERT_TRUE(book.finish(ended(6, ActivityEnd::kSucceeded), handle, outcome));
  EXPECT_EQ(handle, "b");
  EXPECT_EQ(outcome.verdict, GoalOutcome::Verdict::kSucceeded);
  EXPECT_EQ(outcome.text, "entropy below the goal's threshold");
  EXPECT_FALSE(book.finish(ended(7, ActivityEnd::kSucceeded), handle, outcome));
}

TEST(GoalBook, AnInterruptionWithoutAKnownCauseSaysInterrupted) {
  EXPECT_EQ(goalOutcome(ended(8, ActivityEnd::kInterrupted), "").text, "interrupted");
}
