#pragma once
// A sequential input turned into text on several threads, written in input order: this thread
// reads chunks of items ahead while worker threads format the chunks before, each chunk in one
// share of consecutive items per worker; whichever worker finishes a chunk's last share writes
// the chunks that are complete, in order, while the others go on formatting. The output is the
// same for any thread count. Used by the per-frame table writers (fap2fdt --all, track2fdt --all).
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "fapkit/core/error.hpp"

namespace fapkit::detail {

// The workers for a thread count: 0 is one per core.
inline std::size_t worker_count(unsigned threads) {
  return threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
}

// read(item) -> bool fills the next item (false at the end); format(worker, item, text) appends
// an item's text (worker in 0..workers-1, one thread each); write(text, items) takes a share,
// on one thread at a time, in order. An exception from a worker, from write or from read is
// rethrown once the workers have stopped, after the chunks before it are written (none of the
// chunk it came from). Returns the items written.
template <class Item, class Read, class Format, class Write>
long long run_ordered_chunks(std::size_t chunk_items, unsigned threads, Read&& read, Format&& format, Write&& write) {
  if (chunk_items == 0) throw InvalidArgument({}, "chunks must hold at least one item");
  const std::size_t workers = worker_count(threads);
  // Worker k's share of a chunk of n: items [k n / workers, (k + 1) n / workers).
  const auto first = [&](std::size_t n, std::size_t k) { return n * k / workers; };
  // Chunks in flight: one being written, one per worker being formatted, one being read.
  struct Slot {
    std::vector<Item> items;
    std::size_t count = 0;
    // Each share's text on its own cache lines: neighbours would share one and stall each
    // other on every append.
    struct alignas(64) Text {
      std::string text;
    };
    std::vector<Text> texts;
    std::size_t shares_left = 0;
    bool complete = false;
    std::exception_ptr failure;
  };
  std::vector<Slot> slots(workers + 2);
  for (Slot& slot : slots) slot.items.resize(chunk_items), slot.texts.resize(workers);

  std::mutex mutex;
  std::condition_variable work_ready, slot_free;
  struct Share {
    std::size_t chunk, share;
  };
  std::deque<Share> queue;
  std::size_t published = 0;  // chunks handed to the workers
  std::size_t next_write = 0;  // the next chunk to write
  bool reading_done = false, writing = false, stopped = false;
  std::exception_ptr failure;  // the first chunk's failure (or write's), in stream order
  long long written = 0;
  const auto slot_of = [&](std::size_t chunk) -> Slot& { return slots[chunk % slots.size()]; };

  // With the lock held: writes the complete chunks from next_write on, unless another thread
  // does already. The lock is released while writing.
  const auto write_ready = [&](std::unique_lock<std::mutex>& lock) {
    if (writing) return;
    writing = true;
    while (!stopped && next_write < published && slot_of(next_write).complete) {
      Slot& slot = slot_of(next_write);
      if (slot.failure) {
        failure = slot.failure;
        stopped = true;
        break;
      }
      lock.unlock();
      std::exception_ptr write_failure;
      try {
        for (std::size_t k = 0; k < workers; ++k)
          write(slot.texts[k].text, static_cast<long long>(first(slot.count, k + 1) - first(slot.count, k)));
      } catch (...) {
        write_failure = std::current_exception();
      }
      lock.lock();
      if (write_failure) {
        failure = write_failure;
        stopped = true;
        break;
      }
      written += static_cast<long long>(slot.count);
      slot.complete = false;
      ++next_write;
      slot_free.notify_all();
    }
    writing = false;
    if (stopped) work_ready.notify_all(), slot_free.notify_all();
  };

  const auto work = [&](unsigned worker) {
    std::unique_lock lock(mutex);
    for (;;) {
      work_ready.wait(lock, [&] { return stopped || !queue.empty() || reading_done; });
      if (stopped || queue.empty()) return;
      const Share task = queue.front();
      queue.pop_front();
      Slot& slot = slot_of(task.chunk);
      lock.unlock();
      std::exception_ptr format_failure;
      try {
        std::string& text = slot.texts[task.share].text;
        text.clear();
        for (std::size_t i = first(slot.count, task.share); i < first(slot.count, task.share + 1); ++i)
          format(worker, slot.items[i], text);
      } catch (...) {
        format_failure = std::current_exception();
      }
      lock.lock();
      if (format_failure && !slot.failure) slot.failure = format_failure;
      if (--slot.shares_left == 0) {
        slot.complete = true;
        write_ready(lock);
      }
    }
  };

  std::exception_ptr read_failure;
  {
    std::vector<std::jthread> running;
    for (std::size_t k = 0; k < workers; ++k) running.emplace_back(work, unsigned(k));
    for (std::size_t chunk = 0;; ++chunk) {
      {
        std::unique_lock lock(mutex);
        // The slot is free once the chunk that held it before is written.
        slot_free.wait(lock, [&] { return stopped || chunk < next_write + slots.size(); });
        if (stopped) break;
      }
      Slot& slot = slot_of(chunk);
      std::size_t count = 0;
      try {
        while (count < chunk_items && read(slot.items[count])) ++count;
      } catch (...) {
        read_failure = std::current_exception();
      }
      if (read_failure || count == 0) break;
      std::lock_guard lock(mutex);
      slot.count = count;
      slot.shares_left = workers;
      slot.failure = nullptr;
      for (std::size_t k = 0; k < workers; ++k) queue.push_back({chunk, k});
      ++published;
      work_ready.notify_all();
      if (count < chunk_items) break;  // the end of the input
    }
    {
      std::unique_lock lock(mutex);
      reading_done = true;
      work_ready.notify_all();
    }
    running.clear();  // joins
  }
  if (failure) std::rethrow_exception(failure);
  if (read_failure) std::rethrow_exception(read_failure);
  return written;
}

}  // namespace fapkit::detail
