// SPDX-License-Identifier: MIT
#include "video/frame_queue.h"

namespace armbench::video {

FrameQueue::FrameQueue(int buffers, size_t bytes) : storage_(buffers) {
  empty_.slots.resize(buffers);
  full_.slots.resize(buffers);
  for (auto& buffer : storage_) {
    buffer.resize(bytes);
    empty_.push_back(buffer.data());
  }
}

unsigned char* FrameQueue::AcquireEmpty() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return aborted_ || !empty_.empty(); });
  if (aborted_) return nullptr;
  return empty_.pop_front();
}

void FrameQueue::PushFull(unsigned char* buffer) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    full_.push_back(buffer);
  }
  changed_.notify_all();
}

void FrameQueue::Close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

unsigned char* FrameQueue::PopFull() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return aborted_ || closed_ || !full_.empty(); });
  if (aborted_ || full_.empty()) return nullptr;
  return full_.pop_front();
}

void FrameQueue::ReleaseEmpty(unsigned char* buffer) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    empty_.push_back(buffer);
  }
  changed_.notify_all();
}

void FrameQueue::Abort() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    aborted_ = true;
  }
  changed_.notify_all();
}

}  // namespace armbench::video
