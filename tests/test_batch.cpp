#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "fap_text.hpp"
#include "fapkit/core/batch.hpp"
#include "fapkit/model/fdt.hpp"
#include "support.hpp"

using namespace fapkit;
using namespace fapkit::test;

namespace {

std::string good_fap(int value) { return "2.1 x 25 1\n" + mask_line({3}) + "\n0 " + std::to_string(value) + "\n"; }

}  // namespace

TEST_CASE("expand_paths: folders become their files of the extension, recursive and sorted") {
  TempDir dir;
  fs::create_directories(dir / "b/deep");
  write_text(dir / "c.fap", "");
  write_text(dir / "a.fap", "");
  write_text(dir / "b/deep/z.fap", "");
  write_text(dir / "b/notes.txt", "");
  write_text(dir / "b/y.fap.bak", "");
  const std::string folder = dir.path().string();
  auto files = expand_paths({folder}, ".fap");
  CHECK(files == std::vector<std::string>{(dir / "a.fap").string(), (dir / "b/deep/z.fap").string(),
                                          (dir / "c.fap").string()});
  // Files and "-" stay as given, in the given order, even when missing.
  files = expand_paths({"-", (dir / "missing.fap").string(), (dir / "b").string()}, ".fap");
  CHECK(files == std::vector<std::string>{"-", (dir / "missing.fap").string(), (dir / "b/deep/z.fap").string()});
  CHECK(expand_paths({(dir / "b").string()}, ".txt") == std::vector<std::string>{(dir / "b/notes.txt").string()});
}

TEST_CASE("run_batch: in-order results, failures isolated, progress to total") {
  const std::size_t n = 200;
  std::vector<long> squares(n, -1);
  auto work = [&](std::size_t item, unsigned) {
    if (item % 7 == 3) throw std::runtime_error("item " + std::to_string(item) + " fails");
    squares[item] = static_cast<long>(item * item);
  };
  std::vector<std::vector<BatchResult>> runs;
  for (unsigned threads : {1u, 4u, 0u}) {
    INFO("threads " << threads);
    std::fill(squares.begin(), squares.end(), -1);
    std::vector<std::size_t> completed_order, progress_seen;
    std::thread::id callback_thread;
    bool one_callback_thread = true;
    auto note_thread = [&] {
      if (callback_thread == std::thread::id{}) callback_thread = std::this_thread::get_id();
      one_callback_thread = one_callback_thread && callback_thread == std::this_thread::get_id();
    };
    BatchOptions options;
    options.threads = threads;
    options.completed = [&](std::size_t item, const BatchResult&) { note_thread(), completed_order.push_back(item); };
    options.progress = [&](std::size_t done, std::size_t total) {
      note_thread();
      CHECK(total == n);
      progress_seen.push_back(done);
    };
    auto results = run_batch(n, work, options);
    REQUIRE(results.size() == n);
    for (std::size_t i = 0; i < n; ++i) {
      bool fails = i % 7 == 3;
      CHECK(results[i].ok == !fails);
      CHECK(results[i].error == (fails ? "item " + std::to_string(i) + " fails" : ""));
      CHECK(squares[i] == (fails ? -1 : static_cast<long>(i * i)));
    }
    std::vector<std::size_t> expected_order(n);
    for (std::size_t i = 0; i < n; ++i) expected_order[i] = i;
    CHECK(completed_order == expected_order);
    REQUIRE_FALSE(progress_seen.empty());
    CHECK(progress_seen.back() == n);
    CHECK(std::is_sorted(progress_seen.begin(), progress_seen.end()));
    CHECK(one_callback_thread);
    runs.push_back(results);
  }
  for (const auto& run : runs) {
    for (std::size_t i = 0; i < n; ++i) CHECK((run[i].ok == runs[0][i].ok && run[i].error == runs[0][i].error));
  }
}

TEST_CASE("run_batch: workers are exclusive, several threads really run, nothing to do") {
  CHECK(batch_workers(4, 2) == 2);
  CHECK(batch_workers(3, 100) == 3);
  CHECK(batch_workers(0, 1) == 1);
  CHECK(batch_workers(5, 0) == 1);

  const unsigned workers = batch_workers(3, 60);
  std::vector<std::atomic<int>> busy(workers);
  std::atomic<bool> overlap{false};
  std::atomic<int> running{0}, most_running{0};
  BatchOptions options;
  options.threads = 3;
  auto results = run_batch(
      60,
      [&](std::size_t, unsigned worker) {
        if (busy[worker]++ != 0) overlap = true;
        int now = ++running;
        for (int seen = most_running; now > seen && !most_running.compare_exchange_weak(seen, now);) {}
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        --running;
        --busy[worker];
      },
      options);
  CHECK(std::all_of(results.begin(), results.end(), [](auto& r) { return r.ok; }));
  CHECK_FALSE(overlap);
  CHECK(most_running > 1);
  CHECK(most_running <= 3);

  bool called = false;
  options.completed = [&](std::size_t, const BatchResult&) { called = true; };
  CHECK(run_batch(0, [](std::size_t, unsigned) {}, options).empty());
  CHECK_FALSE(called);
}

TEST_CASE("validate on a folder: one bad file among good ones") {
  TempDir dir;
  fs::create_directories(dir / "more");
  for (int i = 0; i < 5; ++i) write_text(dir / ("good" + std::to_string(i) + ".fap"), good_fap(i));
  write_text(dir / "more/good9.fap", good_fap(9));
  write_text(dir / "bad.fap", "2.1 x 25 1\n" + mask_line({3}) + "\n0 abc\n");
  write_text(dir / "readme.txt", "not a stream");

  for (const char* jobs : {"1", "3"}) {
    INFO("jobs " << jobs);
    CommandResult r = run_fapkit({"validate", "-j", jobs, dir.path().string()});
    CHECK(r.exit_code == 1);
    CHECK(count_lines(r.out) == 7);
    // Sorted path order: bad.fap, good0..4.fap, more/good9.fap.
    CHECK(r.out.rfind((dir / "bad.fap").string() + ": invalid: ", 0) == 0);
    for (int i = 0; i < 5; ++i)
      CHECK(contains(r.out, (dir / ("good" + std::to_string(i) + ".fap")).string() + ": valid, 1 frame,"));
    CHECK(contains(r.out, (dir / "more/good9.fap").string() + ": valid, 1 frame,"));
    CHECK(r.out.find("good4.fap") < r.out.find("good9.fap"));
    CHECK(contains(r.err, "7 files: 6 valid, 1 invalid\n"));
    CHECK_FALSE(contains(r.out, "readme"));
  }
  CommandResult all_good = run_fapkit({"validate", (dir / "more").string(), (dir / "good0.fap").string()});
  CHECK(all_good.exit_code == 0);
  CHECK(contains(all_good.err, "2 files: 2 valid, 0 invalid\n"));

  TempDir empty;
  CommandResult none = run_fapkit({"validate", empty.path().string()});
  CHECK(none.exit_code == 1);
  CHECK(contains(none.err, "no .fap files found"));
}

TEST_CASE("info on a folder: every readable file described in order, failures counted") {
  TempDir dir;
  write_text(dir / "a.fap", good_fap(1));
  write_text(dir / "b.fap", "2.1 x 25 1\n" + mask_line({3}) + "\n");
  write_text(dir / "c.fap", good_fap(2));
  CommandResult r = run_fapkit({"info", dir.path().string()});
  CHECK(r.exit_code == 1);
  CHECK(r.out.rfind("file: " + (dir / "a.fap").string() + "\n", 0) == 0);
  CHECK(contains(r.out, "quirks: none\n\nfile: " + (dir / "c.fap").string() + "\n"));
  CHECK_FALSE(contains(r.out, "b.fap"));
  CHECK(contains(r.err, "fapkit: error: " + (dir / "b.fap").string() + ":3:1: "));
  CHECK(contains(r.err, "3 files, 1 failed\n"));
}

TEST_CASE("fap2fdt on a folder: the mean table, one failing stream writes nothing") {
  TempDir dir, out;
  const fs::path wave = test_data() / "wave.fap";
  fs::create_directories(dir / "joy");
  write_text(dir / "joy/one.fap", read_text(wave));
  write_text(dir / "joy/two.fap", read_text(wave));
  const std::string folder = (dir / "joy").string();
  const std::string table = (out / "joy.fdt").string();

  CommandResult single = run_fapkit({"fap2fdt", wave.string(), "-q", "-o", (out / "single.fdt").string()});
  REQUIRE(single.exit_code == 0);
  CommandResult r = run_fapkit({"fap2fdt", folder + "/", "-j", "2", "-o", table});
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, (dir / "joy/one.fap").string() + ": "));
  CHECK(r.err.find("one.fap") < r.err.find("two.fap"));
  Fdt mean = read_fdt(table);
  Fdt one = read_fdt((out / "single.fdt").string());
  CHECK(mean.expression == "joy");
  CHECK(mean.subjects == 2);
  for (int region = 1; region <= region_count; ++region)
    for (std::size_t k = 0; k < quadratic_parameter_count; ++k)
      CHECK(mean.region(region).parameters()[k] == doctest::Approx(one.region(region).parameters()[k]).epsilon(1e-12));

  write_text(dir / "joy/three.fap", "2.1 x 25 1\n");
  const std::string failing = (out / "failing.fdt").string();
  r = run_fapkit({"fap2fdt", folder, "-o", failing});
  CHECK(r.exit_code == 1);
  CHECK(contains(r.err, "fapkit: error: " + (dir / "joy/three.fap").string() + ":"));
  CHECK(contains(r.err, (dir / "joy/two.fap").string() + ": "));
  CHECK(contains(r.err, "1 of 3 inputs failed"));
  CHECK_FALSE(fs::exists(failing));
}
