// A real Slurm on localhost (docs/cluster.md): munged, slurmctld and slurmd
// started by the test with a minimal slurm.conf in a temp folder, a 4-task
// array of a quick scenario and the merge that depends on it, submitted by
// tools/slurm/submit.sh; the merged run must equal a single-machine run.
// Skips (saying why) only when the Slurm or MUNGE binaries are not installed
// (Debian: slurm-wlm, munge; tools/setup.sh installs them).
#include <gtest/gtest.h>
#include <fcntl.h>
#include <pwd.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli_run.hpp"
#include "core/paths.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char* const kMunged = "/usr/sbin/munged";
const char* const kSlurmctld = "/usr/sbin/slurmctld";
const char* const kSlurmd = "/usr/sbin/slurmd";

std::string find_on_path(const std::string& name) {
  const std::string out = oac::test::run_shell_captured("command -v " + name).output;
  return out.empty() || out[0] != '/' ? "" : out.substr(0, out.find('\n'));
}

// Daemons in the foreground, as children of the test, so they are stopped
// by pid whatever happens to the test (the destructor runs on failures too).
class Daemons {
 public:
  explicit Daemons(fs::path dir) : dir_(std::move(dir)) {}
  ~Daemons() {
    if (!jobs_.empty()) oac::test::run_shell_captured("scancel " + jobs_);
    for (auto it = pids_.rbegin(); it != pids_.rend(); ++it) ::kill(*it, SIGTERM);
    for (pid_t pid : pids_) {
      bool gone = false;
      for (int k = 0; k < 100 && !gone; ++k) {
        gone = ::waitpid(pid, nullptr, WNOHANG) == pid;
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (!gone) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
      }
    }
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  void start(const std::string& log_name, std::vector<std::string> argv) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int log = ::open((dir_ / log_name).c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(log, 1);
      ::dup2(log, 2);
      std::vector<char*> args;
      for (auto& a : argv) args.push_back(a.data());
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    pids_.push_back(pid);
  }
  bool all_alive() {
    for (pid_t pid : pids_)
      if (::waitpid(pid, nullptr, WNOHANG) != 0) return false;
    return true;
  }
  std::string jobs_;  // to cancel when the test ends early
 private:
  fs::path dir_;
  std::vector<pid_t> pids_;
};

std::string log_of(const fs::path& dir) {
  std::string text;
  for (const char* f : {"munged.out", "slurmctld.out", "slurmd.out", "slurmctld.log", "slurmd.log"})
    if (fs::exists(dir / f)) text += std::string("--- ") + f + "\n" + oac::read_text_file(dir / f) + "\n";
  return text;
}

json summary_without_timing(const fs::path& dir) {
  json s = json::parse(oac::read_text_file(dir / "summary.json"));
  for (const char* machine_dependent : {"timing", "command", "merged_from"}) s.erase(machine_dependent);
  return s;
}

}  // namespace

TEST(Slurm, ArrayOfShardsAndMergeEqualASingleMachineRun) {
  for (const char* binary : {kMunged, kSlurmctld, kSlurmd})
    if (!fs::exists(binary)) GTEST_SKIP() << binary << " is not installed (Debian: apt-get install slurm-wlm munge)";
  for (const char* client : {"sbatch", "sinfo", "scontrol", "munge"})
    if (find_on_path(client).empty()) GTEST_SKIP() << client << " is not on PATH (Debian: apt-get install slurm-wlm munge)";

  // A short path: the MUNGE socket path must fit in sockaddr_un.
  const fs::path dir = fs::temp_directory_path() / ("oacslurm" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "state");
  fs::create_directories(dir / "spool");
  Daemons daemons(dir);

  std::string host = oac::test::run_shell_captured("hostname -s").output;
  host = host.substr(0, host.find('\n'));
  const passwd* pw = ::getpwuid(::geteuid());
  ASSERT_NE(pw, nullptr);
  const std::string user = pw->pw_name;
  // Ports of our own, away from a system Slurm's 6817/6818.
  const int port = 20000 + 2 * static_cast<int>(::getpid() % 20000);
  {
    std::ifstream random("/dev/urandom", std::ios::binary);
    std::ofstream key(dir / "munge.key", std::ios::binary);
    for (int i = 0; i < 1024; ++i) key.put(static_cast<char>(random.get()));
  }
  fs::permissions(dir / "munge.key", fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  const std::string d = dir.string();
  {
    std::ofstream conf(dir / "slurm.conf");
    conf << "ClusterName=oactest\n"
         << "SlurmctldHost=" << host << "(127.0.0.1)\n"
         << "SlurmctldPort=" << port << "\nSlurmdPort=" << port + 1 << "\n"
         << "SlurmUser=" << user << "\nSlurmdUser=" << user << "\n"
         << "AuthType=auth/munge\nCredType=cred/munge\nAuthInfo=socket=" << d << "/munge.socket\n"
         << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
         << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
         << "SlurmctldLogFile=" << d << "/slurmctld.log\nSlurmdLogFile=" << d << "/slurmd.log\n"
         << "PlugStackConfig=" << d << "/plugstack.conf\n"
         << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nJobAcctGatherType=jobacct_gather/none\n"
         << "AccountingStorageType=accounting_storage/none\nSwitchType=switch/none\nMpiDefault=none\n"
         << "SelectType=select/cons_tres\nSelectTypeParameters=CR_CPU\nReturnToService=2\nMinJobAge=600\n"
         << "NodeName=" << host << " NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN\n"
         << "PartitionName=test Nodes=" << host << " Default=YES MaxTime=INFINITE State=UP\n";
  }
  std::ofstream(dir / "plugstack.conf").flush();
  ::setenv("SLURM_CONF", (dir / "slurm.conf").c_str(), 1);

  daemons.start("munged.out", {kMunged, "-F", "--force", "-S", d + "/munge.socket", "--key-file=" + d + "/munge.key",
                               "--log-file=" + d + "/munged.log", "--pid-file=" + d + "/munged.pid",
                               "--seed-file=" + d + "/munged.seed"});
  for (int k = 0; k < 100 && !fs::exists(dir / "munge.socket"); ++k) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(dir / "munge.socket")) << log_of(dir);
  daemons.start("slurmctld.out", {kSlurmctld, "-D", "-i", "-f", d + "/slurm.conf"});
  daemons.start("slurmd.out", {kSlurmd, "-D", "-N", host, "-f", d + "/slurm.conf"});

  std::string state;
  for (int k = 0; k < 120; ++k) {
    state = oac::test::run_shell_captured("sinfo -h -o %t").output;
    if (state.rfind("idle", 0) == 0 || state.rfind("mix", 0) == 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  ASSERT_EQ(state.substr(0, 4), "idle") << "the node did not come up:\n" << state << log_of(dir);

  const std::string file = std::string(OACBENCH_SOURCE_DIR) + "/scenarios/settle/foam_10_random.yaml";
  const fs::path out = dir / "out";
  const std::string submit = "OACBENCH='" + std::string(OACBENCH_BINARY) + "' '" + std::string(OACBENCH_SOURCE_DIR) +
                             "/tools/slurm/submit.sh' '" + file + "' '" + out.string() + "' 4 --trials 6";
  const std::string submitted = oac::test::run_shell_captured(submit).output;
  const auto merge_at = submitted.find("merge ");
  ASSERT_NE(merge_at, std::string::npos) << submitted << log_of(dir);
  const std::string merge_job = submitted.substr(merge_at + 6, submitted.find('\n', merge_at) - merge_at - 6);
  daemons.jobs_ = submitted.substr(6, submitted.find('\n') - 6) + " " + merge_job;

  std::string job_state;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(240);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string info = oac::test::run_shell_captured("scontrol -o show job " + merge_job).output;
    const auto at = info.find("JobState=");
    job_state = at == std::string::npos ? info : info.substr(at + 9, info.find(' ', at) - at - 9);
    // COMPLETING is transient: the job's processes have exited, slurmd is still cleaning up.
    if (job_state != "PENDING" && job_state != "RUNNING" && job_state != "CONFIGURING" && job_state != "COMPLETING") break;
    ASSERT_TRUE(daemons.all_alive()) << "a daemon died:\n" << log_of(dir);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  std::string job_logs;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".out") job_logs += "--- " + e.path().filename().string() + "\n" + oac::read_text_file(e.path());
  ASSERT_EQ(job_state, "COMPLETED") << submitted << job_logs << log_of(dir);
  daemons.jobs_.clear();

  // The same run on this machine alone.
  ASSERT_EQ(oac::test::run_cli({"run", file, "--out", (dir / "single").string(), "--trials", "6", "-j", "2"}), 0);
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(fs::exists(out / ("shard" + std::to_string(k)) / "summary.json")) << k;
  EXPECT_EQ(oac::test::records(out / "merged" / "trials.jsonl", true), oac::test::records(dir / "single" / "trials.jsonl", true));
  EXPECT_EQ(summary_without_timing(out / "merged"), summary_without_timing(dir / "single"));
}
