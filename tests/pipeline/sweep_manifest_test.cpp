// A sweep's manifest: its lines read and refused together, and the share of them one task of a
// sharded sweep (--shard, or a Slurm job array) renders.
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "core/error.h"
#include "pipeline/sweep_manifest.h"
#include "scratch_directory.h"

namespace lucent {
namespace {

// An environment of the given variables only.
Environment environmentOf(std::map<std::string, std::string> variables) {
  return [variables = std::move(variables)](const char* name) {
    const auto it = variables.find(name);
    return it == variables.end() ? nullptr : it->second.c_str();
  };
}

std::string pointerOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.problems()[0].pointer;
  }
  return "(no error)";
}

TEST(Shard, TheFlagNamesIt) {
  EXPECT_EQ(shardOf("1/4", environmentOf({})), (Shard{1, 4}));
  EXPECT_EQ(shardOf("0/1", environmentOf({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})), (Shard{0, 1}))
      << "the flag wins over the job array";
  for (const char* bad : {"4/4", "1/0", "1", "a/b", "-1/4", "1/4/2", "1/1000001"})
    EXPECT_EQ(pointerOf([&] { shardOf(bad, environmentOf({})); }), "--shard") << bad;
}

TEST(Shard, ASlurmTaskIsCountedFromTheArraysFirstId) {
  EXPECT_EQ(shardOf("", environmentOf({})), (Shard{0, 1})) << "not sharded: the whole manifest";
  EXPECT_EQ(shardOf("", environmentOf({{"SLURM_ARRAY_TASK_ID", "3"}})), (Shard{0, 1})) << "an id without a count is no array";
  EXPECT_EQ(shardOf("", environmentOf({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "8"}})), (Shard{3, 8}));
  EXPECT_EQ(shardOf("", environmentOf({{"SLURM_ARRAY_TASK_ID", "8"}, {"SLURM_ARRAY_TASK_COUNT", "8"}, {"SLURM_ARRAY_TASK_MIN", "1"}})),
            (Shard{7, 8}))
      << "sbatch --array=1-8";
  EXPECT_EQ(pointerOf([] {
              shardOf("", environmentOf({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "8"}, {"SLURM_ARRAY_TASK_MIN", "1"}}));
            }),
            "SLURM_ARRAY_TASK_ID");
  EXPECT_EQ(pointerOf([] {
              shardOf("", environmentOf({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "x"}}));
            }),
            "SLURM_ARRAY_TASK_COUNT");
  EXPECT_EQ(pointerOf([] {
              shardOf("", environmentOf({{"SLURM_ARRAY_TASK_ID", "14"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}));
            }),
            "SLURM_ARRAY_TASK_ID")
      << "--array=0-15:5 has ids with a step: not one of 4 shards";
}

class Manifest : public ::testing::Test {
 protected:
  test::ScratchDirectory scratch{"lucent-manifest"};
  std::string path = (scratch.path() / "sweep.jsonl").string();

  void write(const std::string& text) { std::ofstream(path) << text; }

  // The lines `shard` renders, by label, each line read as the command line reads it.
  std::vector<std::string> linesOf(const Shard& shard) {
    std::vector<std::string> mine;
    readManifest(path, shard, [&](const std::string& line, const std::string& label, bool isMine) {
      const ManifestLine entry = readManifestLine(line, label);
      if (isMine) mine.push_back(label);
      return entry.output;
    });
    return mine;
  }
};

const std::string kLine = R"({"output": "OUT.png", "scene": {"model": {"uri": "m.glb"}}})";
std::string lineWriting(const std::string& output) {
  std::string line = kLine;
  return line.replace(line.find("OUT"), 3, output);
}

TEST_F(Manifest, AShardTakesEveryNthLineThatIsNotBlank) {
  write(lineWriting("a") + "\n\n" + lineWriting("b") + "\n  \t\n" + lineWriting("c") + "\n" + lineWriting("d") + "\n");
  EXPECT_EQ(linesOf({0, 1}), (std::vector<std::string>{path + ":1", path + ":3", path + ":5", path + ":6"}));
  EXPECT_EQ(linesOf({1, 2}), (std::vector<std::string>{path + ":3", path + ":6"}));
  EXPECT_EQ(linesOf({4, 5}), std::vector<std::string>{}) << "a shard beyond the lines has nothing to do";
}

TEST_F(Manifest, EveryLineThatIsNotAJobIsRefusedTogetherWhicheverShardItFallsTo) {
  write(lineWriting("a") + "\n{\"output\": 3}\n" + lineWriting("b") + "\n" + lineWriting("a") + "\nnot json\n");
  try {
    linesOf({0, 4});
    FAIL();
  } catch (const InputError& e) {
    std::vector<std::string> pointers;
    for (const Problem& p : e.problems()) pointers.push_back(p.pointer);
    EXPECT_EQ(pointers, (std::vector<std::string>{path + ":2", path + ":4: /output", path + ":5: /"}));
    EXPECT_NE(std::string(e.what()).find("writes a.png, as an earlier line does"), std::string::npos) << e.what();
  }
}

TEST_F(Manifest, ALineIsBounded) {
  write(lineWriting("a") + "\n" + std::string(kMaxManifestLine + 1, ' ') + "x\n");
  try {
    linesOf({0, 1});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.problems()[0].pointer, path + ":2");
    EXPECT_NE(std::string(e.what()).find("at most 16777216 are allowed"), std::string::npos) << e.what();
  }
}

TEST_F(Manifest, WithoutLinesOrWithoutAFileItIsRefused) {
  write("\n \n");
  EXPECT_EQ(pointerOf([&] { linesOf({0, 1}); }), path);
  path = (scratch.path() / "missing.jsonl").string();
  EXPECT_NE(pointerOf([&] { linesOf({0, 1}); }), "(no error)");
}

}  // namespace
}  // namespace lucent
