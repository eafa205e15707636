#include "campaign/mpi_pool.h"

#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

namespace talus::campaign {
namespace {

constexpr int request_tag = 1;  // worker -> 0: the outcome of its last case, and "next?"
constexpr int answer_tag = 2;   // 0 -> worker: the next case's index, or -1: stop
// rank 0 looks for requests this often: a blocking receive would spin a core that its own
// case needs (open mpi polls).
constexpr auto poll_interval = std::chrono::milliseconds(20);

nlohmann::json outcome_json(long long index, const CaseOutcome& o) {
  return {{"index", index},     {"status", static_cast<int>(o.status)},
          {"wall_s", o.wall_s}, {"exit_code", o.exit_code},
          {"error", o.error},   {"signal", o.signal}};
}

CaseOutcome outcome_of(const nlohmann::json& j) {
  CaseOutcome o;
  o.status = static_cast<CaseStatus>(j.at("status").get<int>());
  o.wall_s = j.at("wall_s").get<double>();
  o.exit_code = j.at("exit_code").get<int>();
  o.error = j.at("error").get<std::string>();
  o.signal = j.at("signal").get<int>();
  return o;
}

// this rank and its node, for what it reports: "rank 2 on node7".
std::string where_am_i() {
  int rank = 0, length = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  char host[MPI_MAX_PROCESSOR_NAME] = {};
  MPI_Get_processor_name(host, &length);
  return "rank " + std::to_string(rank) + " on " +
         std::string(host, static_cast<std::size_t>(length));
}

void coordinate(const std::filesystem::path& root, const std::vector<Case>& cases,
                const PoolOptions& o, CaseQueue& queue, int ranks) {
  // the answers to the other ranks from a thread of their own; rank 0's own cases run on this
  // thread, where openmp runs at full speed (case_pool.cpp).
  std::thread answer([&] {
    int working = ranks - 1;
    while (working > 0) {
      int waiting = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, request_tag, MPI_COMM_WORLD, &waiting, &status);
      if (!waiting) {
        std::this_thread::sleep_for(poll_interval);
        continue;
      }
      int length = 0;
      MPI_Get_count(&status, MPI_CHAR, &length);
      std::string text(static_cast<std::size_t>(length), '\0');
      MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, request_tag, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
      const nlohmann::json report = nlohmann::json::parse(text);
      const long long done = report.at("index").get<long long>();
      if (done >= 0) queue.done(static_cast<std::size_t>(done), outcome_of(report));
      // a rank that cannot reach the sweep's folder gets no case: the others run them.
      const bool unusable = report.contains("unusable");
      if (unusable) {
        const std::string why = "talus: " + report.at("unusable").get<std::string>() +
                                "; its cases go to the other ranks\n";
        std::cerr << why;
      }
      const auto next = unusable ? std::nullopt : queue.next();
      const long long reply = next ? static_cast<long long>(*next) : -1;
      MPI_Send(&reply, 1, MPI_LONG_LONG, status.MPI_SOURCE, answer_tag, MPI_COMM_WORLD);
      if (reply < 0) --working;
    }
  });
  while (const auto i = queue.next()) queue.done(*i, run_case(root, cases[*i], o));
  answer.join();
}

void work(const std::filesystem::path& root, const std::vector<Case>& cases, const PoolOptions& o) {
  nlohmann::json first = outcome_json(-1, {});
  // rank 0 wrote sweep.json before any case went out: a rank that does not see it writes
  // elsewhere (the folder not shared with its node) and is told to stop.
  std::error_code ec;
  if (!std::filesystem::exists(root / "sweep.json", ec))
    first["unusable"] = where_am_i() + ": " + (root / "sweep.json").string() +
                        " is not there (is the sweep's folder shared with this node?)";
  std::string report = first.dump();
  for (;;) {
    MPI_Send(report.data(), static_cast<int>(report.size()), MPI_CHAR, 0, request_tag,
             MPI_COMM_WORLD);
    long long index = -1;
    MPI_Recv(&index, 1, MPI_LONG_LONG, 0, answer_tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (index < 0) return;
    CaseOutcome outcome = run_case(root, cases[static_cast<std::size_t>(index)], o);
    if (!outcome.error.empty()) outcome.error = where_am_i() + ": " + outcome.error;
    report = outcome_json(index, outcome).dump();
  }
}

}  // namespace

bool mpi_launched() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

MpiWorld::MpiWorld(int* argc, char*** argv) {
  int provided = 0;
  // one thread at a time calls mpi: on rank 0 the answering thread while cases run, then the
  // main thread.
  MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  MPI_Finalize();
}

int MpiWorld::broadcast(int value) const {
  MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

std::vector<CaseOutcome> run_cases_mpi(const std::filesystem::path& root,
                                       const std::vector<Case>& cases, const PoolOptions& o,
                                       const MpiWorld& world) {
  if (world.rank() != 0) {
    work(root, cases, o);
    return {};
  }
  PoolOptions one = o;
  one.jobs = 1;
  CaseQueue queue(cases, root, one, world.size());
  coordinate(root, cases, one, queue, world.size());
  return queue.outcomes();
}

}  // namespace talus::campaign
