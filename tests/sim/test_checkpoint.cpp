// Checkpoints: a run of T s with a checkpoint at T/2 and a run stopped at T/2
// and resumed for T/2 reach bit-identical states and time series, with every
// kind of per-rod state an effect carries (kicks, tumbles, speed
// fluctuations) and the observables' memory between samples; SIGINT writes a
// checkpoint that resumes; bad resumes are refused.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "checkpoint_bytes.h"
#include "run_binary.h"

using abrods::testing::run_abrods;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A checkpoint's saved state: what follows the scene it records (magic line,
// source, INI text, settings), which differs between the two runs.
std::string saved_state(const std::string& path) {
  const std::string f = slurp(path);
  const size_t at = abrods::testing::state_start(f);
  return f.substr(at, f.size() - abrods::testing::kTrailer - at);
}

// A mixture with every effect that carries state from step to step, a trap,
// and a checkpoint interval that is not a multiple of the sample interval.
const std::string kScene =
    "-q --dt 0.01 --trap.theta 100 --species A,B --A.count 120 --B.count 120 --tau 20 --A.epsilon "
    "0.3 "
    "--B.run-time 2 --B.tumble-time 0.3 --B.shuffle 0.05 --output.sample-every 0.7 "
    "--output.checkpoint-every 6.3 --output.trap-flux true --output.plug-exchange true";

TEST(Checkpoint, ResumedRunIsBitIdentical) {
  const std::string whole = "ck_whole", part = "ck_part";
  auto r =
      run_abrods(kScene + " --duration 12.6 --output.checkpoint " + whole +
                 ".ckpt --output.timeseries " + whole + ".csv --output.snapshot " + whole + ".xyz");
  ASSERT_EQ(r.code, 0) << r.out;
  r = run_abrods(kScene + " --duration 6.3 --output.checkpoint " + part + ".ckpt");
  ASSERT_EQ(r.code, 0) << r.out;
  // Continued in place, at the interval the checkpoint records.
  r = run_abrods("-q --resume " + part + ".ckpt --duration 12.6 --output.checkpoint " + part +
                 ".ckpt --output.timeseries " + part + ".csv --output.snapshot " + part + ".xyz");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string a = slurp(whole + ".csv"), b = slurp(part + ".csv");
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 15);
  EXPECT_EQ(a, b) << "time series differ";
  EXPECT_EQ(slurp(whole + ".xyz"), slurp(part + ".xyz")) << "final states differ";
  // Bit for bit: the final states (rods, effects' and observers' state, the
  // whole time series in binary) as the end-of-run checkpoints hold them.
  const std::string sa = saved_state(whole + ".ckpt"), sb = saved_state(part + ".ckpt");
  EXPECT_GT(sa.size(), 240u * 7 * 8);
  EXPECT_TRUE(sa == sb) << "final states differ";
}

TEST(Checkpoint, InterruptWritesOneThatResumes) {
  std::remove("ck_sig.ckpt");
  const std::string out =
      abrods::testing::interrupt_abrods("-q --duration 60 --output.checkpoint ck_sig.ckpt", 2, "")
          .out;
  ASSERT_NE(out.find("rc=130"), std::string::npos) << out;
  ASSERT_FALSE(slurp("ck_sig.ckpt").empty());
  const auto r = run_abrods("-q --resume ck_sig.ckpt --duration 60");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("eta = "), std::string::npos) << r.out;
}

TEST(Checkpoint, BadResumesAreRefused) {
  auto r = run_abrods("--resume /nonexistent.ckpt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("/nonexistent.ckpt"), std::string::npos) << r.out;
  {
    std::ofstream f("ck_not.ckpt");
    f << "dt = 0.02\n";
  }
  r = run_abrods("--resume ck_not.ckpt");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("not a usable abrods checkpoint"), std::string::npos) << r.out;
  r = run_abrods("-q --duration 1 --output.checkpoint ck_ok.ckpt");
  ASSERT_EQ(r.code, 0) << r.out;
  r = run_abrods("--resume ck_ok.ckpt --tau 3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--tau would change the run"), std::string::npos) << r.out;
  // Outputs that add columns to the time series are the checkpoint's.
  r = run_abrods("--resume ck_ok.ckpt --duration 2 --output.trap-flux true");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--output.trap-flux true: the run was made with false"), std::string::npos)
      << r.out;
  r = run_abrods("--resume ck_ok.ckpt --duration 2 --output.plug-exchange true");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--output.plug-exchange true: the run was made with false"),
            std::string::npos)
      << r.out;
  r = run_abrods("--resume ck_ok.ckpt --duration 2 --output.plug-exchange-margin 0.45");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--output.plug-exchange-margin 0.45: the run was made with 0"),
            std::string::npos)
      << r.out;
  r = run_abrods("--resume ck_ok.ckpt --duration 0.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("give a longer duration"), std::string::npos) << r.out;
  // A truncated checkpoint.
  const std::string whole = slurp("ck_ok.ckpt");
  {
    std::ofstream f("ck_cut.ckpt", std::ios::binary);
    f << whole.substr(0, whole.size() / 2);
  }
  r = run_abrods("--resume ck_cut.ckpt --duration 2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("ck_cut.ckpt: not a usable abrods checkpoint (its checksum does not match"),
            std::string::npos)
      << r.out;
}

// Any damage is caught by the checksum: one bit anywhere, the last byte, a
// few bytes. Nothing is written, and the damaged file is left as it was.
TEST(Checkpoint, DamagedOnesAreRefusedByTheirChecksum) {
  ASSERT_EQ(run_abrods("-q --duration 1 --output.checkpoint ck_crc.ckpt").code, 0);
  const std::string good = slurp("ck_crc.ckpt");
  for (const size_t at : {good.size() / 2, good.size() - 1, size_t(30), good.size() - 10}) {
    std::string bad = good;
    bad[at] = char(bad[at] ^ 0x10);
    std::ofstream("ck_bad.ckpt", std::ios::binary) << bad;
    std::remove("ck_bad.csv");
    const auto r =
        run_abrods("-q --resume ck_bad.ckpt --duration 2 --output.timeseries ck_bad.csv");
    EXPECT_EQ(r.code, 2) << "byte " << at << ": " << r.out;
    EXPECT_NE(r.out.find("--resume ck_bad.ckpt: not a usable abrods checkpoint"), std::string::npos)
        << r.out;
    EXPECT_EQ(slurp("ck_bad.ckpt"), bad);
    EXPECT_FALSE(std::ifstream("ck_bad.csv").good()) << "byte " << at;
  }
}

// Intact bytes in another build's layout (here: a state one value longer,
// with a checksum made to match) are refused by the layout signature.
TEST(Checkpoint, AnotherLayoutIsRefused) {
  ASSERT_EQ(run_abrods("-q --duration 1 --output.checkpoint ck_lay.ckpt").code, 0);
  const std::string f = slurp("ck_lay.ckpt");
  std::string body = abrods::testing::body_of(f);
  body.append(sizeof(double), '\0');
  std::ofstream("ck_lay2.ckpt", std::ios::binary)
      << abrods::testing::with_trailer(body, abrods::testing::layout_of(f));
  const auto r = run_abrods("-q --resume ck_lay2.ckpt --duration 2");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("another layout"), std::string::npos) << r.out;
}

// A checkpoint of format 1 (no byte-order mark, no trailer) still resumes,
// to the same end state as the one it was made from, and says it is unverified.
TEST(Checkpoint, FormatOneStillResumes) {
  ASSERT_EQ(run_abrods("-q --duration 1 --output.checkpoint ck_v2.ckpt").code, 0);
  const std::string f = slurp("ck_v2.ckpt");
  const std::string v1 = "abrods checkpoint 1\n" + f.substr(abrods::testing::scene_start(f),
                                                            f.size() - abrods::testing::kTrailer -
                                                                abrods::testing::scene_start(f));
  std::ofstream("ck_v1.ckpt", std::ios::binary) << v1;
  auto r = run_abrods("-q --resume ck_v1.ckpt --duration 2 --output.checkpoint ck_v1_end.ckpt");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("format 1, without a checksum"), std::string::npos) << r.out;
  r = run_abrods("-q --resume ck_v2.ckpt --duration 2 --output.checkpoint ck_v2_end.ckpt");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(saved_state("ck_v1_end.ckpt"), saved_state("ck_v2_end.ckpt"));
}

// A resumed run writes checkpoints only where its own command line says:
// not to the path recorded in the file it resumes (here a copy's original,
// made read-only), and never over a read-only file.
TEST(Checkpoint, ResumeWritesOnlyTheCheckpointItIsGiven) {
  std::remove("ck_base.ckpt");
  ASSERT_EQ(run_abrods("-q --duration 1 --output.checkpoint ck_base.ckpt "
                       "--output.checkpoint-every 0.5")
                .code,
            0);
  std::ofstream("ck_copy.ckpt", std::ios::binary) << slurp("ck_base.ckpt");
  const std::string base = slurp("ck_base.ckpt");
  auto r = run_abrods("-q --resume ck_copy.ckpt --duration 2");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(slurp("ck_base.ckpt"), base) << "the recorded checkpoint path was written";
  r = run_abrods("-q --resume ck_copy.ckpt --duration 2 --output.checkpoint-every 0.5");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--output.checkpoint-every needs --output.checkpoint FILE"),
            std::string::npos)
      << r.out;
  // Continued in place, as abrods-sweep does: the state was read whole first.
  r = run_abrods("-q --resume ck_copy.ckpt --duration 2 --output.checkpoint ck_copy.ckpt");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(slurp("ck_copy.ckpt"), base);
  chmod("ck_base.ckpt", 0444);
  r = run_abrods("-q --resume ck_copy.ckpt --duration 3 --output.checkpoint ck_base.ckpt");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("--output.checkpoint ck_base.ckpt: is read-only"), std::string::npos)
      << r.out;
  EXPECT_EQ(slurp("ck_base.ckpt"), base);
  chmod("ck_base.ckpt", 0644);
}

}  // namespace

// The checkpoint at `path` as a build before `key` wrote it: the setting taken out.
std::string without_setting(const std::string& path, const std::string& key) {
  using abrods::testing::u64_at;
  const std::string f = slurp(path);
  size_t at = abrods::testing::scene_start(f);
  auto skip_string = [&] { at += sizeof(uint64_t) + u64_at(f, at); };
  skip_string();
  skip_string();
  const size_t count_at = at;
  const uint64_t settings = u64_at(f, at);
  at += sizeof settings;
  std::string kept;
  uint64_t left = 0;
  for (uint64_t k = 0; k < settings; ++k) {
    const size_t start = at;
    const std::string name = f.substr(at + sizeof(uint64_t), u64_at(f, at));
    skip_string();
    skip_string();
    if (name != key) {
      kept += f.substr(start, at - start);
      ++left;
    }
  }
  EXPECT_EQ(left + 1, settings) << "the checkpoint recorded " << key << " once";
  std::string old = f.substr(0, count_at);
  old.append(reinterpret_cast<const char*>(&left), sizeof left);
  const std::string body = abrods::testing::body_of(f);
  return abrods::testing::with_trailer(old + kept + body.substr(at), abrods::testing::layout_of(f));
}

// engine.turn-sweep and engine.part-substeps came after the first
// checkpoints and changed what a run does: every checkpoint records them
// resolved, and one without a key (made by an older build) resumes with the
// value that behaves as that build did, and says so.
TEST(Checkpoint, LateKeysAreRecordedAndOldCheckpointsResumeWithoutThem) {
  ASSERT_EQ(run_abrods("-q --duration 0.2 --output.checkpoint ck_ts.ckpt").code, 0);
  auto r = run_abrods("--resume ck_ts.ckpt --print-scene");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("turn-sweep = 0.07"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("part-substeps = 8"), std::string::npos) << r.out;
  for (const auto& [key, before] : {std::pair<std::string, std::string>{"engine.turn-sweep", "off"},
                                    {"engine.part-substeps", "1"}}) {
    std::ofstream("ck_ts_old.ckpt", std::ios::binary) << without_setting("ck_ts.ckpt", key);
    r = run_abrods("--resume ck_ts_old.ckpt --print-scene");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find(key.substr(7) + " = " + before), std::string::npos) << key << r.out;
    EXPECT_NE(r.out.find("predates --" + key), std::string::npos) << r.out;
  }
}
