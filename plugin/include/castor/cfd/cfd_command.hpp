#pragma once
// `castor cfd STUDY [--out DIR] [-j N] [--plan] [--shard I/N] [--run ID]... [--collect]
//              [--engine local|slurm|dask ...]` as a library call. The study's cases are independent
// and go through the engines of `castor sweep` (app/sweep_runner.hpp, sweep_slurm.hpp,
// tools/sweep_dask.py): each case is a job whose run folder is OUT/runs/<case id>/ (case_run.hpp).
// A case is done when its folder holds a completed or diverged run of the same case hash, so a
// study killed and started again redoes only what was not finished, and a case whose inputs
// changed is run again. When every case is done (the local engine, --collect, the engines'
// collecting step) the study's report is written into OUT (study_report.hpp).
//
// Exit status: 0 every case completed; 2 bad input, or OpenFOAM is not installed (the message
// says how to install it); 3 a case diverged (its log named; the other cases still run and their
// results are kept); 1 a case failed twice (its message in OUT/runs/<id>/failed.json); 130
// interrupted (finished cases kept; run the same command again to resume).

#include <string>
#include <vector>

namespace castor::cfd {

struct CfdArgs {
  std::string study_path;
  std::string out_dir;  // default: out/cfd/<study file's stem>
  long jobs = 0;        // 0: the number of cores; else 1 ... app::maxPoolJobs()
  bool plan = false;
  std::string shard;                    // "I/N" or ""
  bool collect = false;                 // the report from the case folders, no case run
  std::vector<std::string> only_cases;  // --run ID: just these (the Dask helper's tasks), no report
  std::string engine = "local";         // local, slurm, dask
  std::size_t shards = 0, max_running = 0;
  std::vector<std::string> sbatch_args;
  std::string scheduler;     // dask: tcp://host:port
  std::string command_line;  // as typed, for the folders' lock messages
};

/// Installs its own SIGINT/SIGTERM handling for the local pool (stops the cases cleanly).
int cfdCommand(const CfdArgs& args);

}  // namespace castor::cfd
