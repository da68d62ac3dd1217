#pragma once
// The results database (docs/results-db.md): every `run`, `suite` and
// `compare` appends its runs, parameters, trials and metrics to one SQLite
// file, in the spirit of OMPL's benchmark database, so results of many runs
// and revisions can be queried together with sqlite3 or pandas.
//
// Each call is one transaction (a trial and all its metrics, or a run and its
// parameters), with the rollback journal and synchronous=FULL: a process
// killed at any instant leaves a database in which every trial row that
// exists has all its metrics, and the run shows status 'running'.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <string>

#include "harness/trial_record.hpp"

struct sqlite3;

namespace oac::results {

// What is known about a run before its trials start.
struct RunRecord {
  std::string command;          // run | suite | compare
  std::string command_line;
  std::string scenario;         // the scenario's name
  std::string scenario_key;     // its folder under the output (suite, compare), else the name
  std::string scenario_file;
  std::string experiment;
  std::string strategy;         // compare: the strategy name, else empty
  std::uint64_t seed = 0;
  int trials_planned = 0;
  int shard_index = 0, shard_count = 1;
  std::string out_dir;
  nlohmann::json params = nlohmann::json::object();
};

// Where the binary came from and where it runs: git revision of the source
// tree it was built from (empty when not a git checkout), whether that tree had
// uncommitted changes, the host name.
struct Provenance {
  std::string git_revision;
  bool git_dirty = false;
  std::string machine;
};
Provenance current_provenance();

class ResultsDb {
 public:
  // Opens (creating when missing) the database and its schema. Throws
  // std::runtime_error naming the file on failure.
  explicit ResultsDb(const std::filesystem::path& path);
  ~ResultsDb();
  ResultsDb(const ResultsDb&) = delete;
  ResultsDb& operator=(const ResultsDb&) = delete;

  // Inserts the run (status 'running') and its parameters; returns runs.id.
  std::int64_t begin_run(const RunRecord& run, const Provenance& provenance);
  // Inserts one finished trial record (its trials.jsonl line as the record
  // column) and its metrics. Safe to call from several threads.
  void add_trial(std::int64_t run_id, const harness::TrialRecord& record);
  // Status: finished | interrupted | failed; exit code of the run.
  void finish_run(std::int64_t run_id, const std::string& status, int exit_code);

  sqlite3* handle() { return db_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  void exec(const char* sql);
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  std::mutex mutex_;
};

// The SQL of the schema (also printed into docs/results-db.md).
const char* results_schema_sql();

}  // namespace oac::results
