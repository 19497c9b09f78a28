#pragma once
/// \file
/// Batch tuning: many tuning jobs (configs x methods x seeds, each with optional config
/// overrides) run concurrently on the available cores, each writing its tuned-result JSON
/// atomically, with resume (a finished, matching output is skipped), a summary, and the
/// chattering/MSE Pareto front of one config (`ehstune batch`, `ehstune pareto`).
///
/// The whole batch API in one include; each part has its own header:
/// - jobs_file.hpp: BatchJob, Batch, load_batch (the jobs file, validated)
/// - batch_report.hpp: JobStatus, JobOutcome, BatchReport (what a run reports)
/// - resume.hpp: stale_reason, scan_outputs (finished outputs are kept)
/// - scheduler.hpp: run_batch and its pieces (jobs on the cores of one machine)
/// - batch_summary.hpp: summary.json and summary.md
/// - shards.hpp: --shard K/N and --merge
/// - pareto_batch.hpp: the weighted-sum Pareto front as a batch

#include "ehs/batch/batch_report.hpp"
#include "ehs/batch/batch_summary.hpp"
#include "ehs/batch/jobs_file.hpp"
#include "ehs/batch/pareto_batch.hpp"
#include "ehs/batch/resume.hpp"
#include "ehs/batch/scheduler.hpp"
#include "ehs/batch/shards.hpp"
