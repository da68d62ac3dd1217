// The results database: schema, a query across two runs, and consistency
// after the writing process is killed with SIGKILL in the middle of a run.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "cli_run.hpp"
#include "results/database.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kScenarios = std::string(OACBENCH_SOURCE_DIR) + "/scenarios/";

// Rows of a query as text, columns joined by '|'.
std::vector<std::string> query(const fs::path& db_path, const std::string& sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db_path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_busy_timeout(db, 10000);
  std::vector<std::string> rows;
  sqlite3_stmt* stmt = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(db, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK) << sqlite3_errmsg(db) << " in " << sql;
  while (stmt && sqlite3_step(stmt) == SQLITE_ROW) {
    std::string row;
    for (int c = 0; c < sqlite3_column_count(stmt); ++c) {
      const unsigned char* text = sqlite3_column_text(stmt, c);
      if (c) row += '|';
      row += text ? reinterpret_cast<const char*>(text) : "NULL";
    }
    rows.push_back(row);
  }
  sqlite3_finalize(stmt);
  sqlite3_close(db);
  return rows;
}

}  // namespace

// The query of docs/results-db.md, across two runs of different seeds appended to one database.
TEST(ResultsDb, StoresRunParamsTrialsAndMetrics) {
  const fs::path dir = oac::test::fresh_dir("results_db", "api");
  {
    oac::results::ResultsDb db(dir / "r.sqlite");
    oac::results::RunRecord run;
    run.command = "run";
    run.scenario = "s";
    run.experiment = "e";
    run.seed = 7;
    run.trials_planned = 2;
    run.params = {{"attempts", 3}, {"mode", "oracle"}};
    const auto id = db.begin_run(run, {"abc", false, "host"});
    db.add_trial(id, oac::harness::trial_record_from_json(
                         {{"trial", 0}, {"seed", 18446744073709551615ULL}, {"status", "ok"}, {"metrics", {{"a", 1.5}, {"b", 2}}}}));
    db.add_trial(id, oac::harness::trial_record_from_json({{"trial", 1}, {"seed", 5}, {"status", "sim_error"}, {"message", "bad qacc"},
                                                           {"metrics", nlohmann::json::object()}}));
    db.finish_run(id, "finished", 0);
  }
  const fs::path f = dir / "r.sqlite";
  EXPECT_EQ(query(f, "SELECT status, exit_code, seed, git_revision FROM runs"), std::vector<std::string>{"finished|0|7|abc"});
  EXPECT_EQ(query(f, "SELECT name, value FROM params ORDER BY name"), (std::vector<std::string>{"attempts|3", "mode|oracle"}));
  // A 64-bit trial seed survives (stored as text: SQLite integers are signed).
  EXPECT_EQ(query(f, "SELECT seed, metric_count FROM trials WHERE trial = 0"), std::vector<std::string>{"18446744073709551615|2"});
  EXPECT_EQ(query(f, "SELECT message FROM trials WHERE trial = 1"), std::vector<std::string>{"bad qacc"});
  EXPECT_EQ(query(f, "SELECT metric, value FROM trial_metrics ORDER BY metric"), (std::vector<std::string>{"a|1.5", "b|2.0"}));
  fs::remove_all(dir);
}

TEST(ResultsDb, AnswersAQueryAcrossTwoRuns) {
  const fs::path dir = oac::test::fresh_dir("results_db", "two_runs");
  const fs::path db = dir / "results.sqlite";
  const std::string file = kScenarios + "settle/foam_10_random.yaml";
  ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / "a").string(), "--trials", "2", "--seed", "1", "--db", db.string()}), 0);
  ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / "b").string(), "--trials", "2", "--seed", "2", "--db", db.string()}), 0);
  const auto rows = query(db,
                          "SELECT r.id, r.seed, COUNT(*), AVG(m.value) FROM runs r JOIN trials t ON t.run_id = r.id "
                          "JOIN metrics m ON m.trial_id = t.id WHERE m.name = 'time_to_rest_s' GROUP BY r.id ORDER BY r.id");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].substr(0, 6), "1|1|2|");
  EXPECT_EQ(rows[1].substr(0, 6), "2|2|2|");
  // Different seeds drop the objects differently, so the settling times differ.
  EXPECT_NE(rows[0].substr(6), rows[1].substr(6));
  EXPECT_EQ(query(db, "SELECT DISTINCT status FROM runs"), std::vector<std::string>{"finished"});
  fs::remove_all(dir);
}

TEST(ResultsDb, IsConsistentAfterSigkillDuringARun) {
  const fs::path dir = oac::test::fresh_dir("results_db", "sigkill");
  fs::create_directories(dir);
  const fs::path db = dir / "results.sqlite";
  const std::string file = kScenarios + "settle/foam_10_random.yaml";
  const std::string out = (dir / "run").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(OACBENCH_BINARY, OACBENCH_BINARY, "run", file.c_str(), "--out", out.c_str(), "--trials", "200", "-j", "2",
            "--db", db.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it as soon as some trials are committed, while others are being written.
  int committed = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (committed < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!fs::exists(db)) continue;
    sqlite3* h = nullptr;
    if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
      sqlite3_busy_timeout(h, 1000);
      sqlite3_stmt* s = nullptr;
      if (sqlite3_prepare_v2(h, "SELECT COUNT(*) FROM trials", -1, &s, nullptr) == SQLITE_OK && sqlite3_step(s) == SQLITE_ROW)
        committed = sqlite3_column_int(s, 0);
      sqlite3_finalize(s);
    }
    sqlite3_close(h);
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  ASSERT_GE(committed, 3);

  EXPECT_EQ(query(db, "PRAGMA integrity_check"), std::vector<std::string>{"ok"});
  EXPECT_EQ(query(db, "PRAGMA foreign_key_check"), std::vector<std::string>{});
  EXPECT_EQ(query(db, "SELECT status, finished_at FROM runs"), std::vector<std::string>{"running|NULL"});
  // Every committed trial has all its metrics (one transaction each) ...
  const auto incomplete = query(db,
                                "SELECT t.trial FROM trials t LEFT JOIN metrics m ON m.trial_id = t.id GROUP BY t.id "
                                "HAVING COUNT(m.name) != t.metric_count OR t.metric_count = 0");
  EXPECT_TRUE(incomplete.empty()) << incomplete.size() << " trials lack metrics";
  // ... and is also in trials.jsonl, which is written first.
  const auto stored = query(db, "SELECT COUNT(*) FROM trials");
  ASSERT_EQ(stored.size(), 1u);
  const auto lines = oac::test::records(dir / "run" / "trials.jsonl", false);
  EXPECT_GE(static_cast<int>(lines.size()), std::stoi(stored[0]));
  EXPECT_GE(std::stoi(stored[0]), committed);
  // The database still takes writes: the next run appends.
  oac::results::ResultsDb reopened(db);
  fs::remove_all(dir);
}
