#pragma once
/// Revisions: how the viewer tells that something it made from a piece of state (the constraints it sent to the
/// solver thread, the markers it uploaded, the file it saved, a list it derived) is older than that state. A source
/// stamps every change with a fresh revision (Versioned does it on each assignment); a consumer keeps the revision
/// it last caught up with (SeenRevision), or the value it derived together with it (Cached), and asks
/// `outdated(source revision)`. Nobody counts by hand, so a change cannot go unstamped. GL-free.

#include <cstdint>
#include <optional>
#include <utility>

namespace arap::viewer {

/// One version of some state. Each fresh revision is greater than every one before it in the process, so two
/// sources never share one: a consumer that caught up with the state of one mesh never takes the state made for the
/// next mesh (which starts over) for the one it has seen.
using Revision = std::uint64_t;

/// A revision never handed out before. Thread-safe; cost O(1).
Revision freshRevision();

/// A value with the revision of its latest assignment: the value cannot change without the revision changing.
template <class T>
class Versioned {
 public:
  /// Holds `value` under a fresh revision.
  explicit Versioned(T value = T{}) : value_(std::move(value)) {}
  /// The value as last set.
  const T& value() const { return value_; }
  /// The revision the latest set() (or the construction) took.
  Revision revision() const { return revision_; }
  /// Replaces the value and takes a fresh revision, even when the new value equals the old one (a caller that
  /// wants no change then compares first).
  void set(T value) {
    value_ = std::move(value);
    revision_ = freshRevision();
  }

 private:
  T value_;
  Revision revision_ = freshRevision();
};

/// The revision of a source that a consumer last caught up with (say, the constraints the solver thread has).
class SeenRevision {
 public:
  /// True unless `revision` is the one last marked seen: also when nothing was marked, or it was forgotten since.
  bool outdated(Revision revision) const { return !seen_ || *seen_ != revision; }
  /// The consumer has caught up with the source at `revision`.
  void markSeen(Revision revision) { seen_ = revision; }
  /// The consumer holds nothing of the source any more: the next outdated() is true, whatever it is asked.
  void forget() { seen_.reset(); }

 private:
  std::optional<Revision> seen_;
};

/// A value derived from a source, kept with the revision of the source it was made from, and made again only when
/// the source has another revision.
template <class T>
class Cached {
 public:
  /// The value made from the source at `revision`: `make()` (which returns a T) is called when the value held was
  /// made from another revision, or none; otherwise the value held is returned. Cost: make()'s when outdated, else
  /// O(1).
  template <class Make>
  const T& get(Revision revision, Make&& make) {
    if (madeFrom_.outdated(revision)) {
      value_ = std::forward<Make>(make)();
      madeFrom_.markSeen(revision);
    }
    return value_;
  }
  /// True when get(revision, ...) would make the value again.
  bool outdated(Revision revision) const { return madeFrom_.outdated(revision); }

 private:
  T value_{};
  SeenRevision madeFrom_;
};

}  // namespace arap::viewer
