// End-to-end: `jumpsim sweep` stopped the way real tools stop it, at random moments: `timeout -s
// INT` (the child, then its process group), `kill -INT -PGID` and the PID, SIGTERM then SIGKILL
// after a grace period, two separate SIGINTs; each resumed to the bytes of an uninterrupted sweep.
// Also: one writer per results file, nothing discarded without --force, the resumed summary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "cmd_helpers.hpp"

namespace {

using namespace jumpsim::testing::cmd;
using jumpsim::testing::slurp;

const std::string kBin = JUMPSIM_BIN;

// The stop-and-resume sweep on 2 threads.
std::string sweep(const fs::path& out, const std::string& extra = "") {
  return stop_sweep("", out, extra + " -j 2");
}
// 25 ms a point on 2 threads: the sweep lasts about 0.3 s, so a random moment lands mid-sweep.
// `env` first, so that `setsid` and `timeout` can run the line as it is.
const std::string kSlow = "env JUMPSIM_TEST_POINT_DELAY_US=25000 ";

// The uninterrupted sweep's results.csv.
const std::string& reference() { return stop_reference().first; }

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// After a clean stop: one "kept" line, and a checkpoint that agrees with the partial file (its
// rows and bytes are the file's, and the rows a prefix of the reference's).
void expect_clean_stop(const fs::path& d, const CmdResult& r) {
  EXPECT_EQ(count_of(r.out, " points kept in "), 1u) << r.out;
  const std::string kept = slurp(d / "results.csv.partial");
  EXPECT_EQ(reference().rfind(kept, 0), 0u) << "not a prefix: " << kept;
  const auto j = nlohmann::json::parse(slurp(d / "results.csv.partial.json"));
  EXPECT_EQ(j.at("bytes").get<std::size_t>(), kept.size());
  EXPECT_EQ(j.at("rows").get<std::size_t>(),
            static_cast<std::size_t>(std::count(kept.begin(), kept.end(), '\n')) - 1);
}

// Resumes to the end: the reference's bytes, and no partial, checkpoint or lock file left.
void resume_to_the_end(const fs::path& d) {
  const CmdResult r = sh(sweep(d, "--resume"));
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(slurp(d / "results.csv"), reference());
  EXPECT_FALSE(fs::exists(d / "results.csv.partial"));
  EXPECT_FALSE(fs::exists(d / "results.csv.partial.json"));
  EXPECT_FALSE(fs::exists(d / "results.csv.lock"));
}

// The files of d and their bytes.
std::map<std::string, std::string> files_of(const fs::path& d) {
  std::map<std::string, std::string> files;
  if (!fs::exists(d)) return files;
  for (const auto& e : fs::directory_iterator(d))
    files[e.path().filename().string()] = slurp(e.path());
  return files;
}

// Runs `stop(cmd, ms)` — a shell line stopping the sweep `cmd` after `ms` milliseconds — several
// times at random moments, resuming after each.
template <typename Stop>
void stop_at_random_moments(const std::string& name, int times, Stop stop, bool clean) {
  std::random_device rd;
  const unsigned seed = rd();
  SCOPED_TRACE("seed " + std::to_string(seed));
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ms(50, 320);
  const fs::path d = fresh_dir(name);
  for (int i = 0; i < times; ++i) {
    const int at = ms(rng);
    const auto before = files_of(d);
    const CmdResult r = sh(stop(kSlow + sweep(d, i ? "--resume" : ""), at));
    SCOPED_TRACE(name + " at " + std::to_string(at) + " ms");
    if (r.rc == 130 && r.out.empty()) {
      // The signal came before the process had its handlers (a slow start: the sanitizer build
      // on a loaded machine), and its default action ended it: nothing may have changed.
      EXPECT_EQ(files_of(d), before);
      continue;
    }
    if (r.rc == 0) {  // it finished first
      EXPECT_EQ(slurp(d / "results.csv"), reference());
      break;
    }
    if (clean) {
      ASSERT_EQ(r.rc, 130) << r.out;
      // A stop that lands after the last point, between writing results.csv and sweep.json, says
      // so instead (every point is in results.csv; --resume writes sweep.json).
      if (r.out.find("after writing") != std::string::npos) {
        EXPECT_EQ(slurp(d / "results.csv"), reference());
        break;
      }
      expect_clean_stop(d, r);
    }
  }
  resume_to_the_end(d);
}

TEST(CmdSweepSignals, TimeoutsTwoSigintsAreOneCleanStop) {
  stop_at_random_moments(
      "timeout", 4,
      [](const std::string& cmd, int ms) {
        return "timeout --preserve-status -s INT " + std::to_string(ms / 1000.0) + " " + cmd;
      },
      true);
}

TEST(CmdSweepSignals, AProcessGroupAndItsLeaderSignalledAreOneCleanStop) {
  stop_at_random_moments(
      "pgid", 4,
      [](const std::string& cmd, int ms) {
        return "(setsid " + cmd + " & p=$!; sleep " + std::to_string(ms / 1000.0) +
               "; kill -INT -$p; kill -INT $p; wait $p)";
      },
      true);
}

TEST(CmdSweepSignals, SigtermThenSigkillLosesAtMostThePointsInFlight) {
  // The grace is shorter than a clean stop at times: then SIGKILL lands mid-stop.
  stop_at_random_moments(
      "term_kill", 4,
      [](const std::string& cmd, int ms) {
        return "(" + cmd + " & p=$!; sleep " + std::to_string(ms / 1000.0) +
               "; kill -TERM $p; sleep 0.03; kill -KILL $p 2>/dev/null; wait $p)";
      },
      false);
  stop_at_random_moments(
      "kill", 3,
      [](const std::string& cmd, int ms) {
        return "(" + cmd + " & p=$!; sleep " + std::to_string(ms / 1000.0) +
               "; kill -KILL $p; wait $p)";
      },
      false);
}

TEST(CmdSweepSignals, ALaterSeparateSignalStopsAtOnceAndResumeRecovers) {
  const fs::path d = fresh_dir("second");
  // Points of 1.6 s: the first SIGINT's clean stop waits for them; the second, 1.2 s later, ends
  // the process before they finish.
  const CmdResult r = sh("(JUMPSIM_TEST_POINT_DELAY_US=1600000 " + sweep(d) +
                         " & p=$!; sleep 0.2; kill -INT $p; sleep 1.2; kill -INT $p; wait $p)");
  EXPECT_EQ(r.rc, 130) << r.out;
  EXPECT_NE(r.out.find("stopped at once"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find(" points kept in "), std::string::npos) << r.out;
  resume_to_the_end(d);
}

TEST(CmdSweepSignals, ASecondWriterIsRefusedNamingTheHolderAndAStaleLockDoesNotBlock) {
  const fs::path d = fresh_dir("lock");
  fs::create_directories(d);
  const std::string pidfile = (d.parent_path() / (d.filename().string() + ".pid")).string();
  // A slow sweep (0.5 s a point) in the background, its PID saved.
  ASSERT_EQ(sh("JUMPSIM_TEST_POINT_DELAY_US=500000 " + sweep(d, "-q") +
               " >/dev/null 2>&1 & echo $! > " + pidfile + "; while [ ! -e " +
               (d / "results.csv.partial").string() + " ]; do sleep 0.01; done")
                .rc,
            0);
  const std::string pid = slurp(pidfile).substr(0, slurp(pidfile).find('\n'));
  for (const std::string& second :
       {sweep(d), sweep(d, "--resume"), sweep(d, "--force --grid springs.k_knee=0,1"),
        kBin + " merge " + d.string()}) {
    const CmdResult r = sh(second);
    EXPECT_EQ(r.rc, 2) << second << ": " << r.out;
    EXPECT_NE(r.out.find("PID " + pid), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(d / "results.csv")) << second;
    EXPECT_FALSE(fs::exists(d / "sweep.json")) << second;
  }
  sh("kill -KILL " + pid + "; while kill -0 " + pid + " 2>/dev/null; do sleep 0.01; done");
  ASSERT_TRUE(fs::exists(d / "results.csv.lock"));  // stale: its holder is dead
  resume_to_the_end(d);
  fs::remove(pidfile);
}

TEST(CmdSweepSignals, KeptRowsAndAnotherSweepsResultsAreDiscardedOnlyWithForce) {
  const fs::path d = fresh_dir("discard");
  ASSERT_EQ(sh("JUMPSIM_TEST_INTERRUPT=rows:5 " + sweep(d)).rc, 130);
  const std::string kept = slurp(d / "results.csv.partial");
  for (const std::string& extra : {std::string(""), std::string("--set springs.k_knee=10")}) {
    const CmdResult r = sh(sweep(d, extra));
    EXPECT_EQ(r.rc, 2) << r.out;
    EXPECT_NE(r.out.find("--resume"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--force"), std::string::npos) << r.out;
    EXPECT_EQ(slurp(d / "results.csv.partial"), kept);
  }
  // The resumed summary: this run's points and time, and the points taken from the file.
  const CmdResult resumed = sh(sweep(d, "--resume"));
  ASSERT_EQ(resumed.rc, 0) << resumed.out;
  const auto rows = std::count(kept.begin(), kept.end(), '\n') - 1;
  EXPECT_NE(resumed.out.find(std::to_string(24 - rows) + " computed in "), std::string::npos)
      << resumed.out;
  EXPECT_NE(resumed.out.find(std::to_string(rows) + " taken from results.csv.partial"),
            std::string::npos)
      << resumed.out;
  // A complete results.csv of another grid is kept unless --force.
  const CmdResult other = sh(sweep(d, "--set springs.k_knee=10 -q"));
  EXPECT_EQ(other.rc, 2) << other.out;
  EXPECT_NE(other.out.find("--force"), std::string::npos) << other.out;
  EXPECT_EQ(slurp(d / "results.csv"), reference());
  // The same sweep again is no loss; another with --force replaces it.
  EXPECT_EQ(sh(sweep(d, "-q")).rc, 0);
  EXPECT_EQ(slurp(d / "results.csv"), reference());
  EXPECT_EQ(sh(sweep(d, "--set springs.k_knee=10 -q --force")).rc, 0);
  EXPECT_NE(slurp(d / "results.csv"), reference());
}

}  // namespace
