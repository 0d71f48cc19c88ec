// The campaign (campaign.hpp): the two loops of the thesis's section 6.2, the evaluators, the
// checkpoint after every generation, the progress events and the results folder.
#include "campaign.hpp"

#include <fmt/format.h>
#include <google/protobuf/text_format.h>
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
#include <sstream>
#include <thread>

#include "bus.hpp"
#include "config_identity.hpp"
#include "durable_file.hpp"
#include "campaign_evaluators.hpp"
#include "evaluation.hpp"
#include "flight_report.hpp"
#include "srlv/checkpoint.pb.h"
#include "srlv/core/error.hpp"
#include "srlv/optimization/archipelago.hpp"
#include "srlv/optimization/harmony_search.hpp"
#include "srlv/optimization/thread_evaluator.hpp"
#include "srlv/problem/launcher_problem.hpp"
#include "srlv/problem/reuse_problem.hpp"
#include "vehicle_report.hpp"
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

checkpoint::Member member_message(const optim::Member& m) {
  checkpoint::Member out;
  for (double v : m.x) out.add_x(v);
  for (double v : m.f.objectives) out.add_objectives(v);
  out.set_violation(m.f.violation);
  return out;
}

optim::Member member_of(const checkpoint::Member& m) {
  return {{m.x().begin(), m.x().end()}, {{m.objectives().begin(), m.objectives().end()}, m.violation()}};
}

void write_checkpoint(const fs::path& dir, const optim::Archipelago& a, std::string_view config_text,
                      std::uint64_t seed, std::uint64_t csv_bytes, double elapsed_s) {
  checkpoint::Checkpoint c;
  c.set_config_hash(wire::config_identity(config_text));
  c.set_config_sha256(wire::config_sha256(config_text));
  c.set_seed(seed);
  const auto state = a.state();
  c.set_generation(state.generation);
  c.mutable_progress()->set_last_improvement(state.last_improvement);
  c.mutable_progress()->set_best_objective(state.best_objective);
  for (const auto& island : state.islands) {
    auto* i = c.add_islands();
    for (const auto& m : island.population) *i->add_population() = member_message(m);
    for (double v : island.F) i->add_f(v);
    for (double v : island.CR) i->add_cr(v);
    i->set_random_state(island.random_state);
    i->set_generation(island.generation);
    i->set_evaluations(island.evaluations);
    i->mutable_progress()->set_last_improvement(island.last_improvement);
    i->mutable_progress()->set_best_objective(island.best_objective);
  }
  c.set_generations_csv_bytes(csv_bytes);
  c.set_elapsed_s(elapsed_s);
  // Durable: a kill or a full disk at any moment leaves the last complete checkpoint.
  write_file_durably(dir / "checkpoint.pb", c.SerializeAsString());
}

optim::Archipelago::State state_of(const checkpoint::Checkpoint& c) {
  optim::Archipelago::State s{{}, c.generation(), c.progress().last_improvement(), c.progress().best_objective()};
  for (const auto& i : c.islands()) {
    optim::DeState d;
    for (const auto& m : i.population()) d.population.push_back(member_of(m));
    d.F.assign(i.f().begin(), i.f().end());
    d.CR.assign(i.cr().begin(), i.cr().end());
    d.random_state = i.random_state();
    d.generation = i.generation();
    d.evaluations = i.evaluations();
    d.last_improvement = i.progress().last_improvement();
    d.best_objective = i.progress().best_objective();
    s.islands.push_back(std::move(d));
  }
  return s;
}

optim::ArchipelagoSettings archipelago_settings(const config::Document& doc, const CampaignOptions& o) {
  const auto& c = doc.config().optimizer();
  if (c.has_algorithm() && c.algorithm() != "DE") doc.fail({{"optimizer"}, {"algorithm"}}, "only DE (differential evolution) drives the first loop");
  optim::ArchipelagoSettings s;
  s.islands = c.has_islands() ? c.islands() : 4;
  s.migration_interval = c.has_migration_interval() ? c.migration_interval() : 10;
  s.topology = c.topology() == config::FULLY_CONNECTED ? optim::Topology::fully_connected : optim::Topology::ring;
  s.island.population = c.has_population() ? c.population() : 20;
  s.island.variant = !c.has_variant() || c.variant() == config::JDE ? optim::DeVariant::jde
                     : c.variant() == config::BEST_1_BIN          ? optim::DeVariant::best_1_bin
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

optim::IhsSettings harmony_settings(const config::Document& doc, std::uint64_t seed) {
  const auto& c = doc.config().reuse_optimizer();
  if (c.has_algorithm() && c.algorithm() != "IHS") doc.fail({{"reuse_optimizer"}, {"algorithm"}}, "only IHS (improved harmony search) drives the second loop");
  optim::IhsSettings s;
  if (c.has_memory_size()) s.memory_size = c.memory_size();
  s.improvisations = c.has_improvisations() ? c.improvisations() : 2000;
  if (c.has_batch()) s.batch = c.batch();
  if (c.has_hmcr()) s.hmcr = c.hmcr();
  if (c.has_par_min()) s.par_min = c.par_min();
  if (c.has_par_max()) s.par_max = c.par_max();
  if (c.has_bw_min()) s.bw_min = c.bw_min();
  if (c.has_bw_max()) s.bw_max = c.bw_max();
  s.seed = c.has_seed() ? c.seed() : seed;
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

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f << text;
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
      return fmt::format("campaign {} on DDS domain {}: waiting for evaluators (srlv-evaluator --campaign {} --domain {})", e.campaign, e.domain,
                         e.campaign, e.domain);
    case K::resumed: return fmt::format("resuming at generation {} of {}", e.generation, e.generations);
    case K::return_search: return fmt::format("return: improvisations {:>6}   ", e.evaluations);
    case K::interrupted: return "interrupted: the results are those of the last complete generation";
    case K::finished: return fmt::format("finished: {} evaluations, {} generations", e.evaluations, e.generation);
    case K::generation: break;
  }
  return fmt::format("gen {:>5}/{}  evals {:>7}  {:>6.0f} ev/s  best {:>14.6g}  price {:>10.0f}  {}  feasible {:>3.0f}%  left {}   ", e.generation,
                     e.generations, e.evaluations, e.evaluations_per_s, e.best_fitness, e.best_price_per_flight,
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
  s.processes = o.source == EvaluatorSource::threads ? 0 : o.source != EvaluatorSource::local_processes ? 1 : o.processes < 0 ? static_cast<int>(cores) : o.processes;
  s.out = o.out_dir;
  if (s.out.empty()) throw config::ConfigError(o.config_path, 0, "--out", o.command + " needs --out DIR (or --resume DIR)");
  prepare_results_folder(s.out);
  s.campaign = o.campaign.empty() ? fmt::format("{}-{}-{:08x}", wire::host_name(), getpid(), std::random_device{}()) : o.campaign;  // a nonce: unique
  s.dds_settings.claim_id = !o.campaign.empty();
  if (o.source == EvaluatorSource::external) s.dds_settings.evaluator_wait = std::chrono::minutes(10);  // a scheduler may start them late
  const auto& service = doc->config().service();
  const auto seconds = [&](std::string_view field, double value) {
    if (!(value > 0)) doc->fail({{"service"}, {field}}, "must be positive");
    return std::chrono::milliseconds(static_cast<long>(value * 1000));
  };
  if (service.has_result_deadline_s()) s.dds_settings.result_deadline = seconds("result_deadline_s", service.result_deadline_s());
  if (service.has_evaluator_wait_s()) s.dds_settings.evaluator_wait = seconds("evaluator_wait_s", service.evaluator_wait_s());
}

Campaign::~Campaign() = default;

const CampaignOptions& Campaign::options() const { return s_->o; }
std::uint64_t Campaign::seed() const { return s_->settings.island.seed; }
long Campaign::generations() const { return s_->settings.stop.generations; }
const std::string& Campaign::campaign_id() const { return s_->campaign; }

CampaignResult Campaign::run(const ProgressHandler& on_progress, const std::atomic<bool>* stop) {
  const auto& o = s_->o;
  const auto& doc = s_->doc;
  const auto& settings = s_->settings;
  const auto& launcher = *s_->launcher;
  const auto& space = launcher.space();
  const auto& out = s_->out;
  const auto& config_text = s_->config_text;
  const auto config_hash = s_->config_hash;
  const auto& campaign = s_->campaign;
  const unsigned threads = s_->threads;
  const int processes = s_->processes;
  const auto report = [&](ProgressEvent::Kind kind, long generation, long evaluations) {
    ProgressEvent e;
    e.kind = kind;
    e.campaign = campaign;
    e.domain = o.domain;
    e.generation = generation;
    e.generations = settings.stop.generations;
    e.evaluations = evaluations;
    return e;
  };
  const auto publish = [&](const ProgressEvent& e) {
    if (on_progress) on_progress(e);
  };
  const auto stopped = [&] { return stop && stop->load(); };
  fs::create_directories(out);
  write_text(out / "version.txt", report::version_text() + "\n");  // the build that (last) wrote this folder

  // The evaluators: threads of this process, or evaluator processes on DDS (one partition per
  // campaign): started here and stopped with the campaign, or started by others.
  std::unique_ptr<wire::Bus> bus;
  std::unique_ptr<EvaluatorProcesses> workers;
  std::unique_ptr<CampaignEvaluator> campaign_evaluator;
  if (processes == 0) {
    campaign_evaluator = std::make_unique<ThreadCampaignEvaluator>(launcher, threads);
  } else {
    use_loopback_dds_unless_configured();
    bus = std::make_unique<wire::Bus>(o.domain, campaign, wire::Role::coordinator);
    bus->publish(wire::ProblemMessage{campaign, config_text, wire::model_version(), config_hash});
    if (o.source == EvaluatorSource::local_processes)
      workers = std::make_unique<EvaluatorProcesses>(sibling_executable("srlv-evaluator"), processes, o.domain, campaign);
    else if (o.source == EvaluatorSource::external)
      publish(report(ProgressEvent::Kind::waiting_for_evaluators, 0, 0));
    campaign_evaluator = std::make_unique<DdsCampaignEvaluator>(*bus, campaign, s_->dds_settings);
  }
  auto& evaluator = *campaign_evaluator;

  // First loop: the vehicle and its ascent.
  optim::Archipelago archipelago(space.bounds(), settings);
  double elapsed_before_s = 0;
  std::ofstream generations;
  if (o.resume) {
    checkpoint::Checkpoint c;
    std::ifstream f(out / "checkpoint.pb", std::ios::binary);
    if (!f || !c.ParseFromIstream(&f)) throw InputError((out / "checkpoint.pb").string() + ":0: --resume: no readable checkpoint");
    if (!wire::same_config(c.config_hash(), c.config_sha256(), config_text) || c.seed() != settings.island.seed)
      throw InputError(o.config_path + ":0: --resume: the checkpoint is of another config or seed");
    try {
      archipelago.restore(state_of(c));
    } catch (const std::invalid_argument& e) {
      throw InputError(o.config_path + ":0: --resume: " + e.what());
    }
    check_resume_prefix(out / "generations.csv", c.generations_csv_bytes(),
                        1 + static_cast<std::uint64_t>(c.generation()) * static_cast<std::uint64_t>(settings.islands * settings.island.population));
    fs::resize_file(out / "generations.csv", c.generations_csv_bytes());
    generations.open(out / "generations.csv", std::ios::app);
    elapsed_before_s = c.elapsed_s();
    publish(report(ProgressEvent::Kind::resumed, archipelago.generation(), 0));
  } else {
    generations.open(out / "generations.csv");
    generations << "generation,island,member,fitness,violation,case";
    for (const auto& n : space.names()) generations << ',' << n;
    generations << '\n';
  }
  const auto started = Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(elapsed_before_s));
  ResultJournal journal(out, o.resume, archipelago.generation());  // the archive's records, on disk
  checkpoint::ResultArchive archive;
  archive.set_config_text(config_text);
  archive.set_seed(settings.island.seed);
  for (const auto& n : space.names()) archive.add_parameter_names(n);
  double best_price = 0;
  optim::Vector best_x;
  problem::Evaluation best_eval;
  while (!archipelago.done() && !stopped()) {
    const auto batch = archipelago.ask();
    const auto fitness = evaluator.evaluate(batch);
    archipelago.tell(fitness);
    int feasible = 0;
    for (const auto& e : evaluator.last()) feasible += e.fitness_case == problem::FitnessCase::orbit_reached;
    for (std::size_t k = 0; k < archipelago.islands().size(); ++k) {
      const auto& population = archipelago.islands()[k].population();
      for (std::size_t m = 0; m < population.size(); ++m) {
        const auto& member = population[m];
        generations << archipelago.generation() << ',' << k + 1 << ',' << m + 1 << ',' << fmt::format("{:.10g}", member.f.objectives.front())
                    << ',' << member.f.violation << ',';
        generations << problem::launcher_case_of(member.f, launcher.settings());
        for (double v : member.x) generations << ',' << fmt::format("{:.10g}", v);
        generations << '\n';
      }
    }
    checkpoint::GenerationRecord record;
    record.set_generation(archipelago.generation());
    for (const auto& island : archipelago.islands()) {
      auto* i = record.add_islands();
      for (const auto& m : island.population()) *i->add_population() = member_message(m);
      i->set_generation(island.generation());
      i->set_evaluations(island.evaluations());
    }
    generations.flush();
    if (!generations) throw std::runtime_error(fmt::format("cannot write {}: {}", (out / "generations.csv").string(), std::strerror(errno)));
    sync_file(out / "generations.csv");
    journal.append(record);
    write_checkpoint(out, archipelago, config_text, settings.island.seed, static_cast<std::uint64_t>(generations.tellp()),
                     std::chrono::duration<double>(Clock::now() - started).count());
    const auto best = archipelago.best().front();
    if (best.x != best_x) {  // re-evaluated only when the best changes: the coordinator's CPU is the evaluators'
      best_x = best.x;
      best_eval = launcher.evaluate(best.x);
    }
    best_price = best_eval.price_per_flight;
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    const double rate = static_cast<double>(archipelago.evaluations()) / std::max(1e-9, elapsed);
    const double left = static_cast<double>(settings.stop.generations - archipelago.generation()) * elapsed /
                        static_cast<double>(std::max(1L, archipelago.generation()));
    if (bus) {
      const auto* dds = dynamic_cast<const DdsCampaignEvaluator*>(campaign_evaluator.get());
      bus->publish(wire::ProgressMessage{campaign, archipelago.done() ? "finished" : "running", archipelago.generation(),
                                         settings.stop.generations, archipelago.evaluations(), rate, best.f.objectives.front(), best_price,
                                         best_eval.fitness_case == problem::FitnessCase::orbit_reached,
                                         static_cast<double>(feasible) / static_cast<double>(batch.size()),
                                         dds ? static_cast<std::uint32_t>(dds->live_evaluators()) : 0u, best.x, island_best(archipelago)});
    }
    auto e = report(ProgressEvent::Kind::generation, archipelago.generation(), archipelago.evaluations());
    e.evaluations_per_s = rate;
    e.best_fitness = best.f.objectives.front();
    e.best_price_per_flight = best_price;
    e.feasible_fraction = static_cast<double>(feasible) / static_cast<double>(batch.size());
    e.seconds_left = left;
    e.best_reaches_orbit = best_eval.fitness_case == problem::FitnessCase::orbit_reached;
    publish(e);
  }
  const bool interrupted = stopped() && !archipelago.done();
  if (interrupted) publish(report(ProgressEvent::Kind::interrupted, archipelago.generation(), archipelago.evaluations()));
  long reassigned = 0, dropped = 0;
  if (const auto* dds = dynamic_cast<const DdsCampaignEvaluator*>(campaign_evaluator.get())) {
    reassigned = dds->reassigned();
    dropped = dds->dropped_results();
  }
  const auto best = archipelago.best().front();
  if (best.x != best_x) best_eval = launcher.evaluate(best.x);
  config::Config optimum = launcher.filled(best.x);

  // Second loop: the first stage's return, when it has free parameters and the ascent separates it.
  nlohmann::json parameters = nlohmann::json::object();
  for (std::size_t i = 0; i < space.size(); ++i) parameters[space.names()[i]] = best.x[i];
  std::vector<double> reuse_vector;
  std::string reuse_note;
  {
    const auto filled_doc = config::Document::from_config(optimum, doc->file_name());
    const problem::DesignSpace reuse_space(*filled_doc, problem::Scope::return_trajectory, {"landing_burn_start_altitude_m"});
    const bool reusable = optimum.has_reuse() && optimum.reuse().mode() != config::EXPENDABLE;
    if (launcher.settings().coupled_return) {
      // The vector held the return's parameters already.
    } else if (reusable && reuse_space.size() > 0 && best_eval.fitness_case != problem::FitnessCase::infeasible_vehicle) {
      const problem::ReuseProblem reuse(*filled_doc);
      if (reuse.ascent_flown()) {
        optim::HarmonySearch ihs(reuse_space.bounds(), harmony_settings(*doc, settings.island.seed));
        optim::ThreadEvaluator ihs_evaluator([&](const optim::Vector& x) { return reuse.evaluate(x).fitness; }, threads);
        optim::run(ihs, ihs_evaluator, [&](const optim::Algorithm& a) {
          publish(report(ProgressEvent::Kind::return_search, archipelago.generation(), a.evaluations()));
        });
        // From the front, the landing closest to the requirements: altitude (m) + speed (m/s) + distance (km).
        const auto front = ihs.best();
        const auto score = [](const optim::Member& m) { return m.f.objectives[0] + m.f.objectives[1] + m.f.objectives[2] / 1000; };
        const auto chosen = *std::min_element(front.begin(), front.end(), [&](const auto& a, const auto& b) { return score(a) < score(b); });
        reuse_vector = chosen.x;
        optimum = reuse.filled(chosen.x);
        for (std::size_t i = 0; i < reuse_space.size(); ++i) parameters[reuse_space.names()[i]] = chosen.x[i];
        std::ofstream front_csv(out / "reuse_front.csv");
        front_csv << "f1_altitude,f2_speed,f3_distance";
        for (const auto& n : reuse_space.names()) front_csv << ',' << n;
        front_csv << '\n';
        for (const auto& m : front) {
          front_csv << fmt::format("{:.8g},{:.8g},{:.8g}", m.f.objectives[0], m.f.objectives[1], m.f.objectives[2]);
          for (double v : m.x) front_csv << ',' << fmt::format("{:.10g}", v);
          front_csv << '\n';
        }
      } else {
        reuse_note = "the optimum's first stage did not separate: no return to optimise";
      }
    }
    if (reuse_vector.empty() && reuse_space.size() > 0) {
      // No second loop: the return's free parameters at the middle of their bounds, to fly the optimum.
      std::vector<double> middle;
      for (std::size_t i = 0; i < reuse_space.size(); ++i) middle.push_back((reuse_space.bounds().lower[i] + reuse_space.bounds().upper[i]) / 2);
      optimum = reuse_space.fill(optimum, middle);
      if (reuse_note.empty()) reuse_note = "no return optimised (an expendable or infeasible optimum): its free parameters are at mid-range";
    }
  }

  // The optimum as a config of fixed values, and its reports as the commands print them.
  std::string text;
  google::protobuf::TextFormat::PrintToString(optimum, &text);
  write_text(out / "optimum.pbtxt", "# The optimum of " + o.command + " --config " + o.config_path + ", every parameter fixed.\n" + text);
  const std::string optimum_path = (out / "optimum.pbtxt").string();
  // The optimum of a campaign without a buildable design (every candidate infeasible) may break a
  // rule of a fixed design (a nozzle wider than its interstage, say): that is the campaign's result,
  // reported with its reason, not an error in the user's config.
  std::string unbuildable;
  const auto unless_unbuildable = [&](const auto& read) -> decltype(read()) {
    try {
      return read();
    } catch (const config::ConfigError& e) {
      unbuildable = fmt::format("the optimum is not a buildable design: {}", e.what());
      return {};
    }
  };
  const auto priced = unless_unbuildable([&] { return report::price_config(optimum_path); });
  nlohmann::json result = {{"fitness", best.f.objectives},
                           {"violation", best.f.violation},
                           {"fitness_case", static_cast<int>(best_eval.fitness_case)},
                           {"design_vector", best.x},
                           {"reuse_vector", reuse_vector},
                           {"parameters", parameters},
                           {"price_per_flight", best_eval.price_per_flight},
                           {"gtow_kg", best_eval.gtow_kg},
                           {"feasible", best_eval.fitness_case == problem::FitnessCase::orbit_reached},
                           {"reason", best_eval.reason},
                           {"evaluations", archipelago.evaluations()},
                           {"generations", archipelago.generation()},
                           {"seed", settings.island.seed},
                           {"threads", threads},
                           {"evaluator_processes", processes},
                           {"reassigned_candidates", reassigned},
                           {"dropped_results", dropped},
                           {"wall_time_s", std::chrono::duration<double>(Clock::now() - started).count()}};
  if (priced.priced) {
    result["currency"] = priced.priced->money.currency();
    result["year"] = priced.priced->money.year();
    write_text(out / "vehicle.txt", report::vehicle_text(*priced.priced));
    write_text(out / "cost.txt", report::cost_text(*priced.priced));
    auto json = report::vehicle_json(*priced.priced);
    json["cost"] = report::cost_json(*priced.priced);
    write_text(out / "cost.json", json.dump(2));
  }
  std::string reason;
  const auto flight = unbuildable.empty() ? unless_unbuildable([&] { return report::fly_config(optimum_path, (out / "flight").string(), &reason); })
                                          : std::nullopt;
  if (!unbuildable.empty()) result["reason"] = best_eval.reason.empty() ? unbuildable : best_eval.reason + "; " + unbuildable;
  if (flight) {
    write_text(out / "flight.txt", report::flight_text(*flight));
    write_text(out / "flight.json", report::flight_json(*flight).dump(2));
    if (flight->descent) result["landed"] = flight->descent->landed;
  }
  if (!reuse_note.empty()) result["reuse_note"] = reuse_note;
  write_text(out / "optimum.json", result.dump(2));
  *archive.mutable_optimum() = member_message(best);
  archive.set_evaluations(archipelago.evaluations());
  {
    journal.write_archive(archive, out / "results.pb");  // the whole campaign, also after a resume
  }
  std::string summary = fmt::format("{}: {} evaluations, {} generations, seed {}, {} threads, {:.1f} s\n\n", o.command, archipelago.evaluations(),
                                    archipelago.generation(), settings.island.seed, threads, result["wall_time_s"].get<double>());
  summary += fmt::format("fitness {:.10g} (case {}: {})\n", best.f.objectives.front(), static_cast<int>(best_eval.fitness_case), best_eval.reason);
  if (priced.priced) summary += fmt::format("price per flight {:.0f} {}, GTOW {:.0f} kg\n", best_eval.price_per_flight, priced.priced->money.unit(), best_eval.gtow_kg);
  summary += "\nparameters:\n";
  for (const auto& [name, value] : parameters.items()) summary += fmt::format("  {:<45} {:.6g}\n", name, value.get<double>());
  write_text(out / "summary.txt", summary);
  auto finished = report(ProgressEvent::Kind::finished, archipelago.generation(), archipelago.evaluations());
  finished.best_fitness = best.f.objectives.front();
  finished.best_price_per_flight = best_eval.price_per_flight;
  finished.best_reaches_orbit = best_eval.fitness_case == problem::FitnessCase::orbit_reached;
  publish(finished);
  workers.reset();  // the results are written: stop the evaluator processes (SIGTERM, then SIGKILL after 3 s)
  bus.reset();
  return {result, summary, interrupted};
}

}  // namespace srlv::coordinator
