#include "results/database.hpp"

#include <sqlite3.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "core/paths.hpp"

namespace oac::results {

namespace {

// A prepared statement that finalises itself.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK)
      throw std::runtime_error(std::string("results db: ") + sqlite3_errmsg(db) + " in: " + sql);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  void bind(int i, const std::string& s) { sqlite3_bind_text(stmt_, i, s.c_str(), -1, SQLITE_TRANSIENT); }
  void bind(int i, std::int64_t v) { sqlite3_bind_int64(stmt_, i, v); }
  void bind(int i, double v) { sqlite3_bind_double(stmt_, i, v); }
  void bind_null(int i) { sqlite3_bind_null(stmt_, i); }
  void run() {
    const int rc = sqlite3_step(stmt_);
    if (rc != SQLITE_DONE && rc != SQLITE_ROW) throw std::runtime_error(std::string("results db: ") + sqlite3_errmsg(db_));
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string command_output(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(cmd.c_str(), "r"), ::pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 256> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// A value of a parameter as text: strings as they are, the rest as JSON.
std::string param_text(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

const char* results_schema_sql() {
  return R"sql(
CREATE TABLE IF NOT EXISTS runs (
  id               INTEGER PRIMARY KEY,
  command          TEXT NOT NULL,     -- run | suite | compare
  command_line     TEXT,
  scenario         TEXT NOT NULL,     -- the scenario's name
  scenario_key     TEXT NOT NULL,     -- folder name in a suite or compare (unique there)
  scenario_file    TEXT,
  experiment       TEXT NOT NULL,
  strategy         TEXT,              -- compare: reflex, random, ...; else NULL
  seed             INTEGER NOT NULL,  -- run seed (trial seeds derive from it)
  trials_planned   INTEGER NOT NULL,
  shard_index      INTEGER NOT NULL DEFAULT 0,
  shard_count      INTEGER NOT NULL DEFAULT 1,
  git_revision     TEXT,              -- of the source tree the binary was built from
  git_dirty        INTEGER,           -- 1: that tree had uncommitted changes
  oacbench_version TEXT,
  mujoco_version   TEXT,
  machine          TEXT,              -- host name
  started_at       TEXT NOT NULL,     -- UTC, ISO 8601
  finished_at      TEXT,
  status           TEXT NOT NULL,     -- running | finished | interrupted | failed
  exit_code        INTEGER,
  out_dir          TEXT
);
CREATE TABLE IF NOT EXISTS params (
  run_id INTEGER NOT NULL REFERENCES runs(id),
  name   TEXT NOT NULL,
  value  TEXT,                        -- strings as written, numbers and bools as JSON
  PRIMARY KEY (run_id, name)
);
CREATE TABLE IF NOT EXISTS trials (
  id           INTEGER PRIMARY KEY,
  run_id       INTEGER NOT NULL REFERENCES runs(id),
  trial        INTEGER NOT NULL,      -- trial index, 0-based
  seed         TEXT NOT NULL,         -- trial seed (64-bit unsigned, as decimal text)
  status       TEXT NOT NULL,         -- ok | sim_error | error | failed | skipped
  message      TEXT,
  sim_seconds  REAL,
  wall_seconds REAL,
  metric_count INTEGER NOT NULL,      -- rows this trial has in metrics
  record       TEXT NOT NULL,         -- the trials.jsonl line (details, events, ...)
  UNIQUE (run_id, trial)
);
CREATE TABLE IF NOT EXISTS metrics (
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  name     TEXT NOT NULL,
  value    REAL,
  PRIMARY KEY (trial_id, name)
);
CREATE INDEX IF NOT EXISTS metrics_by_name ON metrics(name);
CREATE INDEX IF NOT EXISTS trials_by_run ON trials(run_id);
CREATE VIEW IF NOT EXISTS trial_metrics AS
  SELECT r.id AS run_id, r.command, r.scenario, r.scenario_key, r.experiment, r.strategy, r.seed AS run_seed,
         r.git_revision, r.started_at, r.machine, t.trial, t.status, m.name AS metric, m.value
  FROM metrics m JOIN trials t ON m.trial_id = t.id JOIN runs r ON t.run_id = r.id;
)sql";
}

Provenance current_provenance() {
  Provenance p;
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) == 0) p.machine = host;
  const std::string git = "git -C '" + source_dir().string() + "' ";
  p.git_revision = command_output(git + "rev-parse HEAD 2>/dev/null");
  if (!p.git_revision.empty())
    p.git_dirty = !command_output(git + "status --porcelain --untracked-files=no 2>/dev/null").empty();
  return p;
}

ResultsDb::ResultsDb(const std::filesystem::path& path) : path_(path) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr) !=
      SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open results database " + path.string() + ": " + msg);
  }
  // Several processes may append to one file (shards on one machine, a suite
  // and a run): wait for the writer instead of failing.
  sqlite3_busy_timeout(db_, 60000);
  // The rollback journal rather than WAL: WAL needs shared memory on one host,
  // and cluster output folders are often on NFS.
  exec("PRAGMA journal_mode=DELETE");
  exec("PRAGMA synchronous=FULL");
  exec("PRAGMA foreign_keys=ON");
  exec("BEGIN IMMEDIATE");
  exec(results_schema_sql());
  exec("COMMIT");
}

ResultsDb::~ResultsDb() { sqlite3_close(db_); }

void ResultsDb::exec(const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw std::runtime_error("results db " + path_.string() + ": " + msg);
  }
}

std::int64_t ResultsDb::begin_run(const RunRecord& run, const Provenance& provenance) {
  std::lock_guard lock(mutex_);
  exec("BEGIN IMMEDIATE");
  try {
    Statement insert(db_,
                     "INSERT INTO runs (command, command_line, scenario, scenario_key, scenario_file, experiment, strategy, "
                     "seed, trials_planned, shard_index, shard_count, git_revision, git_dirty, oacbench_version, "
                     "mujoco_version, machine, started_at, status, out_dir) "
                     "VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,'running',?)");
    insert.bind(1, run.command);
    insert.bind(2, run.command_line);
    insert.bind(3, run.scenario);
    insert.bind(4, run.scenario_key.empty() ? run.scenario : run.scenario_key);
    insert.bind(5, run.scenario_file);
    insert.bind(6, run.experiment);
    if (run.strategy.empty()) insert.bind_null(7); else insert.bind(7, run.strategy);
    insert.bind(8, static_cast<std::int64_t>(run.seed));
    insert.bind(9, static_cast<std::int64_t>(run.trials_planned));
    insert.bind(10, static_cast<std::int64_t>(run.shard_index));
    insert.bind(11, static_cast<std::int64_t>(run.shard_count));
    if (provenance.git_revision.empty()) insert.bind_null(12); else insert.bind(12, provenance.git_revision);
    insert.bind(13, static_cast<std::int64_t>(provenance.git_dirty));
    insert.bind(14, std::string(OACBENCH_VERSION));
    insert.bind(15, std::string(mj_versionString()));
    insert.bind(16, provenance.machine);
    insert.bind(17, utc_now());
    insert.bind(18, run.out_dir);
    insert.run();
    const std::int64_t id = sqlite3_last_insert_rowid(db_);
    Statement param(db_, "INSERT INTO params (run_id, name, value) VALUES (?,?,?)");
    for (const auto& [name, value] : run.params.items()) {
      param.bind(1, id);
      param.bind(2, name);
      param.bind(3, param_text(value));
      param.run();
    }
    exec("COMMIT");
    return id;
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDb::add_trial(std::int64_t run_id, const harness::TrialRecord& record) {
  std::lock_guard lock(mutex_);
  const std::vector<std::pair<std::string, double>> numeric(record.metrics.begin(), record.metrics.end());
  exec("BEGIN IMMEDIATE");
  try {
    Statement insert(db_,
                     "INSERT INTO trials (run_id, trial, seed, status, message, sim_seconds, wall_seconds, metric_count, "
                     "record) VALUES (?,?,?,?,?,?,?,?,?)");
    insert.bind(1, run_id);
    insert.bind(2, static_cast<std::int64_t>(record.index));
    insert.bind(3, std::to_string(record.seed));
    insert.bind(4, std::string(harness::to_string(record.status)));
    if (!record.message.empty()) insert.bind(5, record.message); else insert.bind_null(5);
    insert.bind(6, record.sim_seconds);
    insert.bind(7, record.wall_seconds);
    insert.bind(8, static_cast<std::int64_t>(numeric.size()));
    insert.bind(9, harness::to_json(record).dump());
    insert.run();
    const std::int64_t trial_id = sqlite3_last_insert_rowid(db_);
    Statement metric(db_, "INSERT INTO metrics (trial_id, name, value) VALUES (?,?,?)");
    for (const auto& [name, value] : numeric) {
      metric.bind(1, trial_id);
      metric.bind(2, name);
      metric.bind(3, value);
      metric.run();
    }
    exec("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

void ResultsDb::finish_run(std::int64_t run_id, const std::string& status, int exit_code) {
  std::lock_guard lock(mutex_);
  Statement update(db_, "UPDATE runs SET finished_at = ?, status = ?, exit_code = ? WHERE id = ?");
  update.bind(1, utc_now());
  update.bind(2, status);
  update.bind(3, static_cast<std::int64_t>(exit_code));
  update.bind(4, run_id);
  update.run();
}

}  // namespace oac::results
