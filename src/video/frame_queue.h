// SPDX-License-Identifier: MIT
// Hands preallocated frame buffers from the render thread to the encoder thread: a bounded
// queue, so rendering runs at most `buffers` frames ahead and nothing is allocated per frame.
#pragma once

#include <condition_variable>
#include <mutex>
#include <vector>

namespace armbench::video {

class FrameQueue {
 public:
  FrameQueue(int buffers, size_t bytes);

  // Producer: a free buffer to fill; blocks while all are in use; nullptr after Abort().
  unsigned char* AcquireEmpty();
  void PushFull(unsigned char* buffer);
  // Producer: no more frames; the consumer drains what is queued, then gets nullptr.
  void Close();

  // Consumer: the next filled buffer in order; nullptr when closed and drained, or aborted.
  unsigned char* PopFull();
  void ReleaseEmpty(unsigned char* buffer);

  // Either side failed: both sides get nullptr from now on.
  void Abort();

 private:
  std::vector<std::vector<unsigned char>> storage_;
  std::mutex mutex_;
  std::condition_variable changed_;
  // Fixed-capacity FIFO of buffer pointers (each holds at most storage_.size()).
  struct Ring {
    std::vector<unsigned char*> slots;
    size_t head = 0, count = 0;
    bool empty() const { return count == 0; }
    void push_back(unsigned char* p) { slots[(head + count++) % slots.size()] = p; }
    unsigned char* pop_front() {
      unsigned char* p = slots[head];
      head = (head + 1) % slots.size();
      --count;
      return p;
    }
  };
  Ring empty_, full_;
  bool closed_ = false, aborted_ = false;
};

}  // namespace armbench::video
