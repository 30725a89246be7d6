// The batching rule of the input queue.

#include "input_queue.h"

namespace arap::viewer {

std::vector<InputEvent> InputQueue::takeBatch() {
  std::vector<InputEvent> batch;
  if (events_.empty()) return batch;
  if (events_.front().changesState()) {
    batch.push_back(events_.front());
    events_.pop_front();
    return batch;
  }
  while (!events_.empty() && !events_.front().changesState()) {
    batch.push_back(events_.front());
    events_.pop_front();
  }
  return batch;
}

}  // namespace arap::viewer
