#pragma once
// A sequential input turned into text on several threads, written in input order: this thread
// reads a chunk of items ahead while worker threads format the chunk before it, each its share
// of consecutive items; the shares are written in order, so the output is the same for any
// thread count. Used by the per-frame table writers (fap2fdt --all, track2fdt --all).
#include <algorithm>
#include <cstddef>
#include <exception>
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
// an item's text (worker in 0..workers-1, one thread each); write(text, items) takes a share.
// An exception from a worker or from read is rethrown once the workers have stopped, after the
// chunks before it are written. Returns the items written.
template <class Item, class Read, class Format, class Write>
long long run_ordered_chunks(std::size_t chunk_items, unsigned threads, Read&& read, Format&& format, Write&& write) {
  if (chunk_items == 0) throw InvalidArgument({}, "chunks must hold at least one item");
  const std::size_t workers = worker_count(threads);
  const auto fill = [&](std::vector<Item>& chunk) {
    std::size_t count = 0;
    while (count < chunk.size() && read(chunk[count])) ++count;
    return count;
  };
  // Worker k formats items [k n / workers, (k + 1) n / workers) of a chunk of n.
  const auto first = [&](std::size_t n, std::size_t k) { return n * k / workers; };
  // Each worker's text on its own cache lines: neighbours in one vector would share one and
  // stall each other on every append.
  struct alignas(64) Text {
    std::string text;
  };
  std::vector<Text> texts(workers);
  std::vector<std::exception_ptr> failures(workers);
  std::vector<Item> formatting(chunk_items), reading(chunk_items);
  std::size_t count = fill(formatting);
  long long written = 0;
  while (count > 0) {
    {
      std::vector<std::jthread> running;
      for (std::size_t k = 0; k < workers; ++k)
        running.emplace_back([&, k] {
          try {
            std::string& text = texts[k].text;
            text.clear();
            for (std::size_t i = first(count, k); i < first(count, k + 1); ++i) format(unsigned(k), formatting[i], text);
          } catch (...) {
            failures[k] = std::current_exception();
          }
        });
      std::size_t next = 0;
      std::exception_ptr read_failure;
      try {
        next = fill(reading);
      } catch (...) {
        read_failure = std::current_exception();
      }
      running.clear();  // joins
      for (const std::exception_ptr& failure : failures)
        if (failure) std::rethrow_exception(failure);
      for (std::size_t k = 0; k < workers; ++k)
        write(texts[k].text, static_cast<long long>(first(count, k + 1) - first(count, k)));
      written += static_cast<long long>(count);
      if (read_failure) std::rethrow_exception(read_failure);
      count = next;
    }
    std::swap(formatting, reading);
  }
  return written;
}

}  // namespace fapkit::detail
