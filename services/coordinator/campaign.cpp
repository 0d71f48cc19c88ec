// The campaign (campaign.hpp): the two loops of the thesis's section 6.2, the evaluators, the
// checkpoint after every generation, the progress events and the results folder.
#include "campaign.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <thread>

#include "bus.hpp"
#include "config_identity.hpp"
#include "durable_file.hpp"
#include "campaign_evaluators.hpp"
#include "checkpoint_codec.hpp"
#include "results_folder.hpp"
#include "return_search.hpp"
#include "srlv/checkpoint.pb.h"
#include "srlv/core/error.hpp"
#include "srlv/optimization/archipelago.hpp"
#include "srlv/problem/launcher_problem.hpp"
#include "version.hpp"

namespace srlv::coordinator {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<double> island_best(const optim::Archipelago& a) {
  std::vector<double> out;
  for (const auto& island : a.islands()) out.push_back(island.best().front().f.objectives.front());
  return out;
}

optim::ArchipelagoSettings archipelago_settings(const config::Document& doc, const CampaignOptions& o) {
  const auto& c = doc.config().optimizer();
  if (c.has_algorithm() && c.algorithm() != "DE")
    doc.fail({{"optimizer"}, {"algorithm"}}, "only DE (differential evolution) drives the first loop");
  optim::ArchipelagoSettings s;
  s.islands = c.has_islands() ? c.islands() : 4;
  s.migration_interval = c.has_migration_interval() ? c.migration_interval() : 10;
  s.topology = c.topology() == config::FULLY_CONNECTED ? optim::Topology::fully_connected : optim::Topology::ring;
  s.island.population = c.has_population() ? c.population() : 20;
  s.island.variant = !c.has_variant() || c.variant() == config::JDE ? optim::DeVariant::jde
                     : c.variant() == config::BEST_1_BIN            ? optim::DeVariant::best_1_bin
                     : c.variant() == config::CURRENT_TO_BEST_1_BIN ? optim::DeVariant::current_to_best_1_bin
                                                                    : optim::DeVariant::rand_1_bin;
  if (c.has_f()) s.island.F = c.f();
  if (c.has_cr()) s.island.CR = c.cr();
  s.island.seed = o.seed.value_or(c.has_seed() ? c.seed() : 1);
  s.stop.generations = o.generations.value_or(c.has_generations() ? c.generations() : 100);
  s.stop.evaluations = c.max_evaluations();
  s.stop.stagnation_generations = c.stagnation_generations();
  if (c.has_target_fitness()) s.stop.target_fitness = c.target_fitness();
  if (s.islands < 1) doc.fail({{"optimizer"}, {"islands"}}, "must be at least 1");
  if (s.island.population < 5) doc.fail({{"optimizer"}, {"population"}}, "must be at least 5");
  if (s.stop.generations < 1) doc.fail({{"optimizer"}, {"generations"}}, "must be at least 1");
  if (!(s.island.F > 0 && s.island.F <= 2)) doc.fail({{"optimizer"}, {"F"}}, "must be in (0, 2]");
  if (!(s.island.CR >= 0 && s.island.CR <= 1)) doc.fail({{"optimizer"}, {"CR"}}, "must be in [0, 1]");
  return s;
}

// A loopback-only Cyclone DDS configuration (deploy/cyclonedds/loopback.xml), used when
// CYCLONEDDS_URI is not set: a local campaign keeps its traffic on 127.0.0.1.
constexpr const char* kLoopbackConfig =
    "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>60</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers>"
    "<LeaseDuration>3s</LeaseDuration></Discovery></Domain></CycloneDDS>";

std::string duration_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return fmt::format("{}:{:02d}:{:02d}", s / 3600, (s / 60) % 60, s % 60);
}

}  // namespace

void use_loopback_dds_unless_configured() {
  if (!std::getenv("CYCLONEDDS_URI")) setenv("CYCLONEDDS_URI", kLoopbackConfig, 1);  // inherited by the evaluators
}

std::string sibling_executable(const std::string& name) {
  return (fs::read_symlink("/proc/self/exe").parent_path() / name).string();
}

std::string progress_line(const ProgressEvent& e) {
  using K = ProgressEvent::Kind;
  switch (e.kind) {
    case K::waiting_for_evaluators:
      return fmt::format(
          "campaign {} on DDS domain {}: waiting for evaluators (srlv-evaluator --campaign {} --domain {})", e.campaign,
          e.domain, e.campaign, e.domain);
    case K::resumed: return fmt::format("resuming at generation {} of {}", e.generation, e.generations);
    case K::return_search: return fmt::format("return: improvisations {:>6}   ", e.evaluations);
    case K::interrupted: return "interrupted: the results are those of the last complete generation";
    case K::finished: return fmt::format("finished: {} evaluations, {} generations", e.evaluations, e.generation);
    case K::generation: break;
  }
  return fmt::format(
      "gen {:>5}/{}  evals {:>7}  {:>6.0f} ev/s  best {:>14.6g}  price {:>10.0f}  {}  feasible {:>3.0f}%  left {}   ",
      e.generation, e.generations, e.evaluations, e.evaluations_per_s, e.best_fitness, e.best_price_per_flight,
      e.best_reaches_orbit ? "orbit" : "     ", 100.0 * e.feasible_fraction, duration_text(e.seconds_left));
}

TerminalProgress::TerminalProgress(std::ostream& out, std::chrono::seconds every)
    : out_(out), terminal_((&out == &std::cerr && isatty(2)) || (&out == &std::cout && isatty(1))), every_(every) {}

void TerminalProgress::operator()(const ProgressEvent& e) {
  using K = ProgressEvent::Kind;
  if (e.kind == K::finished) return close();
  const bool rewritten = e.kind == K::generation || e.kind == K::return_search;
  if (rewritten && !terminal_) {  // not a terminal: a whole line now and then
    const auto now = Clock::now();
    if (last_line_ == Clock::time_point{} || now - last_line_ >= every_) {
      out_ << progress_line(e) << '\n' << std::flush;
      last_line_ = now;
    }
    return;
  }
  if (open_ && (!rewritten || e.kind != kind_)) close();
  if (rewritten) {
    out_ << '\r' << progress_line(e) << std::flush;
    open_ = true;
    kind_ = e.kind;
  } else {
    out_ << progress_line(e) << '\n';
  }
}

void TerminalProgress::close() {
  if (open_) out_ << '\n' << std::flush;
  open_ = false;
}

namespace {

// The results folder, made (with its parents) and writable before the campaign starts: a folder that
// cannot be, or a path that is a file, is bad input (exit 2), not a failure after the first loop.
void prepare_results_folder(const fs::path& out) {
  std::error_code error;
  fs::create_directories(out, error);
  if (error) throw InputError(fmt::format("--out {}: cannot make the folder: {}", out.string(), error.message()));
  if (!fs::is_directory(out)) throw InputError(fmt::format("--out {}: exists and is not a folder", out.string()));
  if (::access(out.c_str(), W_OK | X_OK) != 0)
    throw InputError(fmt::format("--out {}: the folder is not writable: {}", out.string(), std::strerror(errno)));
}

}  // namespace

struct Campaign::State {
  CampaignOptions o;
  std::unique_ptr<config::Document> doc;
  optim::ArchipelagoSettings settings;
  std::unique_ptr<problem::LauncherProblem> launcher;
  unsigned threads = 1;
  int processes = 0;
  fs::path out;
  std::string config_text;
  std::uint64_t config_hash = 0;
  std::string campaign;
  DdsSettings dds_settings;
};

Campaign::Campaign(CampaignOptions options) : s_(std::make_unique<State>()) {
  auto& s = *s_;
  s.o = std::move(options);
  const auto& o = s.o;
  s.config_text = config::read_config_file(o.config_path);  // read once: parsed and hashed (the campaign's identity)
  s.config_hash = wire::config_identity(s.config_text);
  s.doc = config::Document::parse(s.config_text, o.config_path);
  const auto& doc = s.doc;
  s.settings = archipelago_settings(*doc, o);
  s.launcher = std::make_unique<problem::LauncherProblem>(*doc, problem::launcher_settings_of(*doc));
  if (s.launcher->space().size() == 0)
    doc->fail({{"stage"}}, "has no free parameter ({ min: .. max: .. }): nothing to optimise; use srlv simulate");
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  s.threads = o.threads > 0 ? o.threads : cores;
  s.processes = o.source == EvaluatorSource::threads           ? 0
                : o.source != EvaluatorSource::local_processes ? 1
                : o.processes < 0                              ? static_cast<int>(cores)
                                                               : o.processes;
  s.out = o.out_dir;
  if (s.out.empty())
    throw config::ConfigError(o.config_path, 0, "--out", o.command + " needs --out DIR (or --resume DIR)");
  prepare_results_folder(s.out);
  s.campaign = o.campaign.empty() ? fmt::format("{}-{}-{:08x}", wire::host_name(), getpid(), std::random_device{}())
                                  : o.campaign;  // a nonce: unique
  s.dds_settings.claim_id = !o.campaign.empty();
  if (o.source == EvaluatorSource::external)
    s.dds_settings.evaluator_wait = std::chrono::minutes(10);  // a scheduler may start them late
  const auto& service = doc->config().service();
  const auto seconds = [&](std::string_view field, double value) {
    if (!(value > 0)) doc->fail({{"service"}, {field}}, "must be positive");
    return std::chrono::milliseconds(static_cast<long>(value * 1000));
  };
  if (service.has_result_deadline_s())
    s.dds_settings.result_deadline = seconds("result_deadline_s", service.result_deadline_s());
  if (service.has_evaluator_wait_s())
    s.dds_settings.evaluator_wait = seconds("evaluator_wait_s", service.evaluator_wait_s());
}

Campaign::~Campaign() = default;

const CampaignOptions& Campaign::options() const { return s_->o; }
std::uint64_t Campaign::seed() const { return s_->settings.island.seed; }
long Campaign::generations() const { return s_->settings.stop.generations; }
const std::string& Campaign::campaign_id() const { return s_->campaign; }

namespace {

// Who evaluates the first loop's candidates: threads of this process, or evaluator processes on DDS
// (one partition per campaign), started here and stopped with the campaign, or started by others.
struct Evaluators {
  std::unique_ptr<wire::Bus> bus;
  std::unique_ptr<EvaluatorProcesses> workers;
  std::unique_ptr<CampaignEvaluator> evaluator;
  const DdsCampaignEvaluator* dds() const { return dynamic_cast<const DdsCampaignEvaluator*>(evaluator.get()); }
};

// The first loop's files: generations.csv (a row per member and generation), the result journal and
// the checkpoint, all durable after every generation.
class GenerationFiles {
 public:
  GenerationFiles(const fs::path& out, bool resume, long generation, std::uint64_t csv_bytes,
                  const std::vector<std::string>& names)
      : out_(out), journal_(out, resume, generation) {
    if (resume) {
      fs::resize_file(out / "generations.csv", csv_bytes);
      csv_.open(out / "generations.csv", std::ios::app);
      return;
    }
    csv_.open(out / "generations.csv");
    csv_ << "generation,island,member,fitness,violation,case";
    for (const auto& n : names) csv_ << ',' << n;
    csv_ << '\n';
  }

  void append(const optim::Archipelago& a, const problem::LauncherProblemSettings& settings,
              const CheckpointHeader& header) {
    for (std::size_t k = 0; k < a.islands().size(); ++k) {
      const auto& population = a.islands()[k].population();
      for (std::size_t m = 0; m < population.size(); ++m) {
        const auto& member = population[m];
        csv_ << a.generation() << ',' << k + 1 << ',' << m + 1 << ','
             << fmt::format("{:.10g}", member.f.objectives.front()) << ',' << member.f.violation << ','
             << problem::launcher_case_of(member.f, settings);
        for (double v : member.x) csv_ << ',' << fmt::format("{:.10g}", v);
        csv_ << '\n';
      }
    }
    csv_.flush();
    if (!csv_)
      throw std::runtime_error(
          fmt::format("cannot write {}: {}", (out_ / "generations.csv").string(), std::strerror(errno)));
    sync_file(out_ / "generations.csv");
    journal_.append(generation_record(a));
    auto h = header;
    h.csv_bytes = static_cast<std::uint64_t>(csv_.tellp());
    write_checkpoint(out_, a, h);
  }

  const ResultJournal& journal() const { return journal_; }

 private:
  fs::path out_;
  std::ofstream csv_;
  ResultJournal journal_;
};

}  // namespace

// The run of one campaign: its state between the phases of Campaign::run.
struct Campaign::Run {
  const State& s;
  const ProgressHandler& on_progress;
  const std::atomic<bool>* stop;
  Evaluators evaluators;
  optim::Archipelago archipelago;
  Clock::time_point started;
  optim::Vector best_x;  // the member `best_eval` evaluated
  problem::Evaluation best_eval;

  Run(const State& state, const ProgressHandler& handler, const std::atomic<bool>* stop_flag)
      : s(state),
        on_progress(handler),
        stop(stop_flag),
        archipelago(state.launcher->space().bounds(), state.settings) {}

  bool stopped() const { return stop && stop->load(); }
  ProgressEvent event(ProgressEvent::Kind kind, long evaluations) const {
    ProgressEvent e;
    e.kind = kind;
    e.campaign = s.campaign;
    e.domain = s.o.domain;
    e.generation = archipelago.generation();
    e.generations = s.settings.stop.generations;
    e.evaluations = evaluations;
    return e;
  }
  void publish(const ProgressEvent& e) const {
    if (on_progress) on_progress(e);
  }

  void start_evaluators() {
    if (s.processes == 0) {
      evaluators.evaluator = std::make_unique<ThreadCampaignEvaluator>(*s.launcher, s.threads);
      return;
    }
    use_loopback_dds_unless_configured();
    evaluators.bus = std::make_unique<wire::Bus>(s.o.domain, s.campaign, wire::Role::coordinator);
    evaluators.bus->publish(wire::ProblemMessage{s.campaign, s.config_text, wire::model_version(), s.config_hash});
    if (s.o.source == EvaluatorSource::local_processes)
      evaluators.workers = std::make_unique<EvaluatorProcesses>(sibling_executable("srlv-evaluator"), s.processes,
                                                                s.o.domain, s.campaign);
    else if (s.o.source == EvaluatorSource::external)
      publish(event(ProgressEvent::Kind::waiting_for_evaluators, 0));
    evaluators.evaluator = std::make_unique<DdsCampaignEvaluator>(*evaluators.bus, s.campaign, s.dds_settings);
  }

  // --resume: the archipelago from the checkpoint, after checking that it is this campaign's and that
  // generations.csv holds what it counts. Returns the checkpoint's csv bytes and wall time.
  std::pair<std::uint64_t, double> restore() {
    const auto path = s.out / "checkpoint.pb";
    checkpoint::Checkpoint c;
    std::ifstream f(path, std::ios::binary);
    if (!f || !c.ParseFromIstream(&f)) throw InputError(path.string() + ":0: --resume: no readable checkpoint");
    if (!wire::same_config(c.config_hash(), c.config_sha256(), s.config_text) || c.seed() != s.settings.island.seed)
      throw InputError(s.o.config_path + ":0: --resume: the checkpoint is of another config or seed");
    try {
      archipelago.restore(state_of(c));
    } catch (const std::invalid_argument& e) {
      throw InputError(s.o.config_path + ":0: --resume: " + e.what());
    }
    const auto members = static_cast<std::uint64_t>(s.settings.islands * s.settings.island.population);
    check_resume_prefix(s.out / "generations.csv", c.generations_csv_bytes(),
                        1 + static_cast<std::uint64_t>(c.generation()) * members);
    publish(event(ProgressEvent::Kind::resumed, 0));
    return {c.generations_csv_bytes(), c.elapsed_s()};
  }

  // The best member's evaluation, again only when the best changes: the coordinator's CPU is the evaluators'.
  void evaluate_best() {
    const auto best = archipelago.best().front();
    if (best.x == best_x) return;
    best_x = best.x;
    best_eval = s.launcher->evaluate(best.x);
  }

  void report_generation(std::size_t batch_size, int feasible) const {
    const auto best = archipelago.best().front();
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    const double rate = static_cast<double>(archipelago.evaluations()) / std::max(1e-9, elapsed);
    const double feasible_fraction = static_cast<double>(feasible) / static_cast<double>(batch_size);
    const bool orbit = best_eval.fitness_case == problem::FitnessCase::orbit_reached;
    if (evaluators.bus) {
      const auto* dds = evaluators.dds();
      evaluators.bus->publish(wire::ProgressMessage{
          s.campaign, archipelago.done() ? "finished" : "running", archipelago.generation(),
          s.settings.stop.generations, archipelago.evaluations(), rate, best.f.objectives.front(),
          best_eval.price_per_flight, orbit, feasible_fraction,
          dds ? static_cast<std::uint32_t>(dds->live_evaluators()) : 0u, best.x, island_best(archipelago)});
    }
    auto e = event(ProgressEvent::Kind::generation, archipelago.evaluations());
    e.evaluations_per_s = rate;
    e.best_fitness = best.f.objectives.front();
    e.best_price_per_flight = best_eval.price_per_flight;
    e.feasible_fraction = feasible_fraction;
    e.seconds_left = static_cast<double>(s.settings.stop.generations - archipelago.generation()) * elapsed /
                     static_cast<double>(std::max(1L, archipelago.generation()));
    e.best_reaches_orbit = orbit;
    publish(e);
  }

  // The first loop (the vehicle and its ascent), from the checkpoint when resuming, to its end or a stop.
  void first_loop(GenerationFiles& files, double elapsed_before_s) {
    started =
        Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(elapsed_before_s));
    auto& evaluator = *evaluators.evaluator;
    while (!archipelago.done() && !stopped()) {
      const auto batch = archipelago.ask();
      archipelago.tell(evaluator.evaluate(batch));
      int feasible = 0;
      for (const auto& e : evaluator.last()) feasible += e.fitness_case == problem::FitnessCase::orbit_reached;
      const double elapsed_s = std::chrono::duration<double>(Clock::now() - started).count();
      files.append(archipelago, s.launcher->settings(),
                   {.config_text = s.config_text, .seed = s.settings.island.seed, .elapsed_s = elapsed_s});
      evaluate_best();
      report_generation(batch.size(), feasible);
    }
  }

  CampaignAnswer answer(ReturnSearchResult search) const {
    const auto* dds = evaluators.dds();
    return {.command = s.o.command,
            .config_path = s.o.config_path,
            .best = archipelago.best().front(),
            .names = s.launcher->space().names(),
            .evaluation = best_eval,
            .search = std::move(search),
            .evaluations = archipelago.evaluations(),
            .generations = archipelago.generation(),
            .seed = s.settings.island.seed,
            .threads = s.threads,
            .evaluator_processes = s.processes,
            .reassigned_candidates = dds ? dds->reassigned() : 0,
            .dropped_results = dds ? dds->dropped_results() : 0,
            .wall_time_s = std::chrono::duration<double>(Clock::now() - started).count()};
  }
};

CampaignResult Campaign::run(const ProgressHandler& on_progress, const std::atomic<bool>* stop) {
  const auto& s = *s_;
  fs::create_directories(s.out);
  write_text(s.out / "version.txt", version_text() + "\n");  // the build that (last) wrote this folder
  Run r(s, on_progress, stop);
  r.start_evaluators();
  const auto [csv_bytes, elapsed_before_s] = s.o.resume ? r.restore() : std::pair<std::uint64_t, double>{0, 0};
  GenerationFiles files(s.out, s.o.resume, r.archipelago.generation(), csv_bytes, s.launcher->space().names());
  r.first_loop(files, elapsed_before_s);
  const bool interrupted = r.stopped() && !r.archipelago.done();
  if (interrupted) r.publish(r.event(ProgressEvent::Kind::interrupted, r.archipelago.evaluations()));
  r.evaluate_best();

  // Second loop: the first stage's return, when it has free parameters and the ascent separates it.
  const auto best = r.archipelago.best().front();
  auto search =
      search_return(s.launcher->filled(best.x),
                    {.problem = s.doc.get(),
                     .coupled = s.launcher->settings().coupled_return,
                     .vehicle_feasible = r.best_eval.fitness_case != problem::FitnessCase::infeasible_vehicle,
                     .seed = s.settings.island.seed,
                     .threads = s.threads},
                    [&](long evaluations) { r.publish(r.event(ProgressEvent::Kind::return_search, evaluations)); });
  const auto written = write_results_folder(s.out, r.answer(std::move(search)));

  checkpoint::ResultArchive archive;  // results.pb: the whole campaign, also after a resume
  archive.set_config_text(s.config_text);
  archive.set_seed(s.settings.island.seed);
  for (const auto& n : s.launcher->space().names()) archive.add_parameter_names(n);
  *archive.mutable_optimum() = member_message(best);
  archive.set_evaluations(r.archipelago.evaluations());
  files.journal().write_archive(archive, s.out / "results.pb");

  auto finished = r.event(ProgressEvent::Kind::finished, r.archipelago.evaluations());
  finished.best_fitness = best.f.objectives.front();
  finished.best_price_per_flight = r.best_eval.price_per_flight;
  finished.best_reaches_orbit = r.best_eval.fitness_case == problem::FitnessCase::orbit_reached;
  r.publish(finished);
  r.evaluators.workers
      .reset();  // the results are written: stop the evaluator processes (SIGTERM, then SIGKILL after 3 s)
  r.evaluators.bus.reset();
  return {written.optimum, written.summary, interrupted};
}

}  // namespace srlv::coordinator
