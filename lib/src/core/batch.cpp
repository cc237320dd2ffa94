#include "fapkit/core/batch.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "fapkit/core/error.hpp"

namespace fapkit {
namespace fs = std::filesystem;

namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::vector<std::string> files_below(const std::string& folder, const std::string& extension) {
  std::vector<std::string> files;
  std::error_code code;
  fs::recursive_directory_iterator it(folder, code), end;
  for (; !code && it != end; it.increment(code))
    if (it->is_regular_file(code) && ends_with(it->path().filename().string(), extension))
      files.push_back(it->path().string());
  if (code) throw IoError({folder}, "cannot list the folder: " + code.message());
  std::sort(files.begin(), files.end());
  return files;
}

BatchResult run_one(const std::function<void(std::size_t, unsigned)>& work, std::size_t item, unsigned worker) {
  try {
    work(item, worker);
    return {};
  } catch (const std::exception& error) {
    return {false, error.what()};
  } catch (...) {
    return {false, "unknown error"};
  }
}

}  // namespace

std::vector<std::string> expand_paths(const std::vector<std::string>& paths, const std::string& extension) {
  std::vector<std::string> expanded;
  for (const std::string& path : paths) {
    std::error_code code;
    if (path != "-" && fs::is_directory(path, code)) {
      auto files = files_below(path, extension);
      expanded.insert(expanded.end(), files.begin(), files.end());
    } else {
      expanded.push_back(path);
    }
  }
  return expanded;
}

unsigned batch_workers(unsigned threads, std::size_t items) {
  unsigned wanted = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  return static_cast<unsigned>(std::clamp<std::size_t>(items, 1, wanted));
}

std::vector<BatchResult> run_batch(std::size_t items, const std::function<void(std::size_t, unsigned)>& work,
                                   const BatchOptions& options) {
  std::vector<BatchResult> results(items);
  if (items == 0) return results;

  // Workers take the next item from a shared counter; the calling thread waits for
  // completions and delivers them in order, so callbacks never need locking.
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::condition_variable finished_one;
  std::vector<bool> finished(items, false);
  std::size_t done = 0;

  const unsigned workers = batch_workers(options.threads, items);
  std::vector<std::jthread> threads;
  threads.reserve(workers);
  for (unsigned worker = 0; worker < workers; ++worker) {
    threads.emplace_back([&, worker] {
      for (std::size_t item = next++; item < items; item = next++) {
        BatchResult result = run_one(work, item, worker);
        {
          std::lock_guard lock(mutex);
          results[item] = std::move(result);
          finished[item] = true;
          ++done;
        }
        finished_one.notify_one();
      }
    });
  }

  std::size_t delivered = 0, reported = 0;
  while (reported < items) {
    std::size_t ready = delivered;
    {
      std::unique_lock lock(mutex);
      finished_one.wait(lock, [&] { return done > reported; });
      reported = done;
      while (ready < items && finished[ready]) ++ready;
    }
    // A finished item's result is written before its flag, under the lock, and never again.
    for (; delivered < ready; ++delivered)
      if (options.completed) options.completed(delivered, results[delivered]);
    if (options.progress) options.progress(reported, items);
  }
  return results;
}

}  // namespace fapkit
