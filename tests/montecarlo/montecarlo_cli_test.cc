// `canyon montecarlo` end to end: determinism over --threads, resume after SIGKILL, MPI equals
// threads, the pipeline smoke campaign, and bad input (exit 2, store untouched).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "montecarlo/trial_store.h"
#include "tests/util/run_command.h"
#include "tests/util/test_data.h"

extern char** environ;

namespace canyon::montecarlo {
namespace {

namespace fs = std::filesystem;

std::string Smoke(const char* name) {
  return (test::SourceRoot() / "tools/campaigns" / name).string();
}

std::string Bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<TrialRecord> AllTrials(const std::string& db) {
  Result<std::unique_ptr<TrialStore>> s = TrialStore::Open(db, false);
  EXPECT_TRUE(s.ok()) << s.error().ToString();
  if (!s) return {};
  Result<std::vector<StoredCampaign>> cs = (*s)->Campaigns();
  EXPECT_TRUE(cs.ok() && cs->size() == 1u);
  if (!cs || cs->size() != 1u) return {};
  Result<std::vector<TrialRecord>> t = (*s)->Trials((*cs)[0].hash);
  EXPECT_TRUE(t.ok());
  return t.ok() ? *t : std::vector<TrialRecord>{};
}

void ExpectSameRows(const std::vector<TrialRecord>& a, const std::vector<TrialRecord>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].index, b[i].index);
    ASSERT_EQ(a[i].seed, b[i].seed);
    ASSERT_EQ(a[i].config_json, b[i].config_json) << i;
    ASSERT_EQ(a[i].metrics_json, b[i].metrics_json) << i;
  }
}

int64_t CountRows(const std::string& db) {
  sqlite3* h = nullptr;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    sqlite3_close(h);
    return -1;
  }
  sqlite3_busy_timeout(h, 2000);
  int64_t n = -1;
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(h, "SELECT count(*) FROM trials", -1, &st, nullptr) == SQLITE_OK &&
      sqlite3_step(st) == SQLITE_ROW) {
    n = sqlite3_column_int64(st, 0);
  }
  sqlite3_finalize(st);
  sqlite3_close(h);
  return n;
}

TEST(MonteCarloCliTest, ThreadCountDoesNotChangeResultsOrSummary) {
  const fs::path dir = test::TempDir("mc_cli_threads");
  const std::string db1 = (dir / "t1.sqlite").string(), db2 = (dir / "t2.sqlite").string();
  test::CommandResult r1 = test::RunCanyon("montecarlo " + Smoke("ambiguity_smoke.yaml") +
                                           " --db " + db1 + " --threads 1");
  ASSERT_EQ(r1.status, 0) << r1.output;
  test::CommandResult r2 = test::RunCanyon("montecarlo " + Smoke("ambiguity_smoke.yaml") +
                                           " --db " + db2 + " --threads 2");
  ASSERT_EQ(r2.status, 0) << r2.output;
  const std::vector<TrialRecord> a = AllTrials(db1);
  EXPECT_EQ(a.size(), 20000u);
  ExpectSameRows(a, AllTrials(db2));
  test::CommandResult s1 = test::RunCanyon("montecarlo summary --db " + db1, true);
  test::CommandResult s2 = test::RunCanyon("montecarlo summary --db " + db2, true);
  ASSERT_EQ(s1.status, 0);
  EXPECT_EQ(s1.output, s2.output);
  EXPECT_NE(s1.output.find("geometry gps6_vs4"), std::string::npos) << s1.output;
  EXPECT_NE(s1.output.find("ratio missed detection"), std::string::npos);
  // Running again finds everything stored and adds nothing.
  test::CommandResult again = test::RunCanyon("montecarlo " + Smoke("ambiguity_smoke.yaml") +
                                              " --db " + db1, true);
  ASSERT_EQ(again.status, 0);
  EXPECT_NE(again.output.find("0 run now"), std::string::npos) << again.output;
  EXPECT_EQ(CountRows(db1), 20000);
}

TEST(MonteCarloCliTest, ResumesAfterSigkillWithNoTrialLostOrDuplicated) {
  const fs::path dir = test::TempDir("mc_cli_kill");
  // Large enough to take a few seconds on one worker.
  const std::string campaign = (dir / "big.yaml").string();
  std::ofstream(campaign) << "name: big\nkind: ambiguity\nseed: 5\nambiguity:\n"
                             "  trials_per_geometry: 60000\n  geometries:\n"
                             "    - {name: a, satellites: [7]}\n    - {name: b, satellites: [4, 4]}\n"
                             "    - {name: c, satellites: [6], virtual_satellites: 4}\n";
  const std::string db = (dir / "k.sqlite").string(), ref = (dir / "ref.sqlite").string();
  std::vector<std::string> args = {CANYON_BIN_PATH_FOR_TESTS, "montecarlo", campaign, "--db", db,
                                   "--threads", "1"};
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&fa);
  // Kill it once some (not all) batches are committed.
  int64_t rows = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    rows = fs::exists(db) ? CountRows(db) : -1;
    if (rows >= 2000) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int st = 0;
  waitpid(pid, &st, 0);
  ASSERT_TRUE(WIFSIGNALED(st)) << "the run finished before it could be killed";
  const int64_t partial = CountRows(db);
  ASSERT_GT(partial, 0);
  ASSERT_LT(partial, 180000);
  test::CommandResult resume =
      test::RunCanyon("montecarlo " + campaign + " --db " + db + " --threads 2", true);
  ASSERT_EQ(resume.status, 0) << resume.output;
  EXPECT_NE(resume.output.find(std::to_string(partial) + " found"), std::string::npos)
      << resume.output;
  test::CommandResult clean = test::RunCanyon("montecarlo " + campaign + " --db " + ref, true);
  ASSERT_EQ(clean.status, 0);
  const std::vector<TrialRecord> got = AllTrials(db);
  ASSERT_EQ(got.size(), 180000u);
  for (size_t i = 0; i < got.size(); ++i) ASSERT_EQ(got[i].index, static_cast<int64_t>(i));
  ExpectSameRows(got, AllTrials(ref));
  EXPECT_EQ(test::RunCanyon("montecarlo summary --db " + db, true).output,
            test::RunCanyon("montecarlo summary --db " + ref, true).output);
}

TEST(MonteCarloCliTest, MpiTwoRanksEqualsThreads) {
  if (test::RunShell("command -v mpirun").status != 0) GTEST_SKIP() << "mpirun not installed";
  const fs::path dir = test::TempDir("mc_cli_mpi");
  const std::string dbm = (dir / "m.sqlite").string(), dbt = (dir / "t.sqlite").string();
  // Under `make sanitize` the ranks run without LeakSanitizer: Open MPI keeps its own state
  // (op tables, plugins unloaded at exit) until the process ends (ignored without ASan).
  test::CommandResult m = test::RunShell(
      "mpirun --allow-run-as-root --oversubscribe -x ASAN_OPTIONS=detect_leaks=0 -np 2 " +
      std::string(CANYON_BIN_PATH_FOR_TESTS) +
      " montecarlo " + Smoke("ambiguity_smoke.yaml") + " --mpi --db " + dbm);
  ASSERT_EQ(m.status, 0) << m.output;
  test::CommandResult t =
      test::RunCanyon("montecarlo " + Smoke("ambiguity_smoke.yaml") + " --db " + dbt + " --threads 2");
  ASSERT_EQ(t.status, 0) << t.output;
  ExpectSameRows(AllTrials(dbm), AllTrials(dbt));
  EXPECT_EQ(test::RunCanyon("montecarlo summary --db " + dbm, true).output,
            test::RunCanyon("montecarlo summary --db " + dbt, true).output);
}

TEST(MonteCarloCliTest, PipelineSmokeRunsAndJudgesMethods) {
  const fs::path dir = test::TempDir("mc_cli_pipeline");
  const std::string db = (dir / "p.sqlite").string();
  test::CommandResult r = test::RunCanyon(
      "montecarlo " + Smoke("pipeline_smoke.yaml") + " --db " + db + " --threads 2");
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<TrialRecord> t = AllTrials(db);
  ASSERT_EQ(t.size(), 8u);
  for (const TrialRecord& x : t) EXPECT_EQ(x.metrics_json.find("\"failed\""), std::string::npos) << x.metrics_json;
  test::CommandResult s = test::RunCanyon("montecarlo summary --db " + db, true);
  ASSERT_EQ(s.status, 0);
  std::printf("%s", s.output.c_str());
  // SPP never fixes; RTK on open sky with the default receiver fixes most epochs.
  auto rate_after = [&s](const std::string& group, const std::string& label) {
    const size_t g = s.output.find(group + ":");
    EXPECT_NE(g, std::string::npos) << group;
    const size_t l = s.output.find(label, g);
    return std::stod(s.output.substr(l + 44, 20));
  };
  EXPECT_EQ(rate_after("open_sky/default/m8t/spp", "fix rate"), 0.0);
  EXPECT_GT(rate_after("open_sky/default/m8t/rtk", "fix rate"), 0.5);
  EXPECT_GT(rate_after("open_sky/default/m8t/rtk", "availability"), 0.9);
}

TEST(MonteCarloCliTest, BadCampaignExitsTwoNamingTheKey) {
  const fs::path dir = test::TempDir("mc_cli_bad");
  const std::string c = (dir / "c.yaml").string(), db = (dir / "x.sqlite").string();
  std::ofstream(c) << "name: t\nkind: ambiguity\nambiguity:\n  trials_per_geometry: 5\n"
                      "  geometries:\n    - {name: a, satellites: [5], elevation: 3}\n";
  test::CommandResult r = test::RunCanyon("montecarlo " + c + " --db " + db);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(c + ":6: ambiguity.geometries[0].elevation: unknown key"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(db));
}

TEST(MonteCarloCliTest, CorruptOrLockedDatabaseExitsTwoUntouched) {
  const fs::path dir = test::TempDir("mc_cli_db");
  const std::string junk_db = (dir / "junk.sqlite").string();
  std::ofstream(junk_db, std::ios::binary) << std::string(4096, '\x5a');
  const std::string junk_before = Bytes(junk_db);
  test::CommandResult r =
      test::RunCanyon("montecarlo " + Smoke("ambiguity_smoke.yaml") + " --db " + junk_db);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("not an SQLite database"), std::string::npos) << r.output;
  EXPECT_EQ(Bytes(junk_db), junk_before);
  EXPECT_EQ(test::RunCanyon("montecarlo summary --db " + junk_db).status, 2);

  // A store with results, held locked by another process (this test).
  const std::string db = (dir / "ok.sqlite").string();
  ASSERT_EQ(test::RunCanyon("montecarlo " + Smoke("ambiguity_smoke.yaml") + " --db " + db).status, 0);
  const std::string before = Bytes(db);
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(h, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr), SQLITE_OK);
  test::CommandResult l =
      test::RunCanyon("montecarlo " + Smoke("ambiguity_smoke.yaml") + " --db " + db);
  EXPECT_EQ(l.status, 2) << l.output;
  EXPECT_NE(l.output.find("locked"), std::string::npos) << l.output;
  sqlite3_exec(h, "ROLLBACK", nullptr, nullptr, nullptr);
  sqlite3_close(h);
  EXPECT_EQ(Bytes(db), before);
  EXPECT_EQ(test::RunCanyon("montecarlo summary --db " + (dir / "missing.sqlite").string()).status, 2);
}

}  // namespace
}  // namespace canyon::montecarlo
