// Fresh revisions, from one sequence for the whole process.

#include "revision.h"

#include <atomic>

namespace arap::viewer {

Revision freshRevision() {
  static std::atomic<Revision> last{0};  // Atomic: any thread may draw one.
  return ++last;
}

}  // namespace arap::viewer
