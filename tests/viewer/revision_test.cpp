// Revisions: fresh ones never repeat, a versioned value cannot change unseen, a consumer sees exactly what it marked,
// and a cached value is made once per revision of its source.

#include "revision.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <functional>
#include <thread>
#include <vector>

namespace arap::viewer {
namespace {

TEST(FreshRevision, NeverRepeatsAndGrows) {
  const Revision first = freshRevision();
  const Revision second = freshRevision();
  EXPECT_GT(second, first);
}

TEST(FreshRevision, NeverHandsOutTheSameRevisionOnTwoThreads) {
  constexpr int kPerThread = 20000;  // Enough draws for two unsynchronised counters to collide.
  std::vector<Revision> a, b;
  const auto draw = [](std::vector<Revision>& out) {
    for (int k = 0; k < kPerThread; ++k) out.push_back(freshRevision());
  };
  std::thread first(draw, std::ref(a));
  std::thread second(draw, std::ref(b));
  first.join();
  second.join();
  std::vector<Revision> all = a;
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(std::adjacent_find(all.begin(), all.end()), all.end()) << "a revision was handed out twice";
  EXPECT_TRUE(std::is_sorted(a.begin(), a.end()));
  EXPECT_TRUE(std::is_sorted(b.begin(), b.end()));
}

TEST(Versioned, TakesAFreshRevisionOnEverySetEvenOfAnEqualValue) {
  Versioned<std::string> name("bar");
  EXPECT_EQ(name.value(), "bar");
  const Revision made = name.revision();
  name.set("spot");
  EXPECT_EQ(name.value(), "spot");
  const Revision renamed = name.revision();
  EXPECT_NE(renamed, made);
  name.set("spot");
  EXPECT_NE(name.revision(), renamed) << "set() is a change, whatever the value";
  // Two values made alike still have revisions of their own.
  EXPECT_NE(Versioned<int>(1).revision(), Versioned<int>(1).revision());
}

TEST(SeenRevision, IsOutdatedUntilMarkedAndAgainWhenTheSourceChangesOrItForgets) {
  Versioned<int> source(1);
  SeenRevision seen;
  EXPECT_TRUE(seen.outdated(source.revision())) << "nothing seen yet";
  seen.markSeen(source.revision());
  EXPECT_FALSE(seen.outdated(source.revision()));
  source.set(2);
  EXPECT_TRUE(seen.outdated(source.revision()));
  seen.markSeen(source.revision());
  EXPECT_FALSE(seen.outdated(source.revision()));
  seen.forget();
  EXPECT_TRUE(seen.outdated(source.revision()));
  // Any number may be tracked, the solver thread's shape versions too: only equality counts.
  SeenRevision version;
  version.markSeen(1);
  EXPECT_FALSE(version.outdated(1));
  EXPECT_TRUE(version.outdated(2));
  EXPECT_TRUE(version.outdated(0));
}

TEST(Cached, MakesTheValueOncePerRevisionOfItsSource) {
  Versioned<std::vector<int>> source({3, 1, 2});
  Cached<std::vector<int>> sorted;
  int made = 0;
  const auto sortedSource = [&] {
    ++made;
    std::vector<int> values = source.value();
    std::sort(values.begin(), values.end());
    return values;
  };
  EXPECT_TRUE(sorted.outdated(source.revision()));
  EXPECT_EQ(sorted.get(source.revision(), sortedSource), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(sorted.get(source.revision(), sortedSource), (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(made, 1);
  EXPECT_FALSE(sorted.outdated(source.revision()));

  source.set({9, 7});
  EXPECT_TRUE(sorted.outdated(source.revision()));
  EXPECT_EQ(sorted.get(source.revision(), sortedSource), (std::vector<int>{7, 9}));
  EXPECT_EQ(made, 2);
}

}  // namespace
}  // namespace arap::viewer
