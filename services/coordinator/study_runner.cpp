// The study runner (study_runner.hpp): a study's campaigns over one evaluator pool, then its tables.
#include "study_runner.hpp"

#include <fmt/format.h>
#include <google/protobuf/text_format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "bus.hpp"
#include "campaign.hpp"
#include "campaign_evaluators.hpp"
#include "exit_status.hpp"
#include "srlv/core/error.hpp"
#include "srlv/study/study.hpp"
#include "version.hpp"

namespace srlv::coordinator {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string read_file(const fs::path& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path.string(), 0, what, "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

json read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  return json::parse(in, nullptr, false);
}

// The study's one progress view: campaigns done, running, queued, and the best so far of each.
class StudyProgress {
 public:
  StudyProgress(const std::vector<std::string>& names, bool quiet)
      : names_(names), quiet_(quiet), state_(names.size(), "queued"), best_(names.size()) {}
  void set_state(std::size_t k, const std::string& state) {
    std::lock_guard lock(mutex_);
    state_[k] = state;
    draw(true);
  }
  void on_event(std::size_t k, const coordinator::ProgressEvent& e) {
    std::lock_guard lock(mutex_);
    if (e.kind == coordinator::ProgressEvent::Kind::generation)
      best_[k] = fmt::format("{} {}/{} {:.0f}{}", names_[k], e.generation, e.generations, e.best_price_per_flight,
                             e.best_reaches_orbit ? " orbit" : "");
    else if (e.kind == coordinator::ProgressEvent::Kind::return_search)
      best_[k] = fmt::format("{} return {}", names_[k], e.evaluations);
    draw(false);
  }
  void close() {
    std::lock_guard lock(mutex_);
    if (!quiet_ && drawn_) std::cerr << '\n';
    drawn_ = false;
  }

 private:
  void draw(bool force) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    std::map<std::string, int> count;
    std::string running;
    for (std::size_t k = 0; k < names_.size(); ++k) {
      ++count[state_[k]];
      if (state_[k] == "running" && !best_[k].empty()) running += " | " + best_[k];
    }
    std::cerr << fmt::format("\rstudy: {} done, {} running, {} queued{}   ", count["done"], count["running"],
                             count["queued"], running)
              << std::flush;
    drawn_ = true;
  }
  std::mutex mutex_;
  std::vector<std::string> names_;
  bool quiet_;
  std::vector<std::string> state_, best_;
  std::chrono::steady_clock::time_point last_{};
  bool drawn_ = false;
};

// One row of the tables: what the variant's results folder says of its optimum.
json row_of(const study::PlannedVariant& v, const fs::path& dir) {
  const auto optimum = read_json(dir / "optimum.json");
  const auto vehicle = read_json(dir / "cost.json");
  const auto flight = read_json(dir / "flight.json");
  json overrides = json::object();
  for (const auto& [path, value] : v.overrides) overrides[path] = value;
  json row = {{"name", v.name}, {"overrides", overrides}, {"results_dir", "variants/" + v.name}};
  if (std::ifstream e(dir / "error.txt"); e) {
    std::string why;
    std::getline(e, why);
    row["error"] = why;
  }
  const auto get = [](const json& j, const char* a, const char* b) {
    return j.is_object() && j.contains(a) && j[a].contains(b) ? j[a][b] : json(nullptr);
  };
  row["price_per_flight"] = get(vehicle, "cost", "price_per_flight");
  row["price_per_kg"] = get(vehicle, "cost", "price_per_kg");
  row["currency"] = optimum.is_object() && optimum.contains("currency") ? optimum["currency"] : json(nullptr);
  row["year"] = optimum.is_object() && optimum.contains("year") ? optimum["year"] : json(nullptr);
  for (const char* f : {"gtow_kg", "inert_mass_kg", "fairing_mass_kg", "length_m"}) row[f] = get(vehicle, "vehicle", f);
  json stages = json::array();
  if (vehicle.is_object() && vehicle.contains("stages"))
    for (const auto& s : vehicle["stages"])
      stages.push_back({{"thrust_vac_N", s["thrust_vac_N"]},
                        {"engine_mass_kg", s["engine_mass_kg"]},
                        {"propellant_mass_kg", s["propellant_mass_kg"]},
                        {"length_m", s["length_m"]},
                        {"inert_mass_kg", s["inert_mass_kg"]},
                        {"tfu_cost", s["tfu_cost"]}});
  row["stages"] = stages;
  row["fitness"] = optimum.is_object() ? optimum["fitness"][0] : json(nullptr);
  row["orbit_reached"] = get(flight, "ascent", "orbit_reached");
  const bool reusable = flight.is_object() && flight.contains("descent");
  row["landed"] = reusable ? flight["descent"]["landed"] : json(nullptr);
  row["landing_distance_m"] = reusable ? flight["descent"]["landing_distance_m"] : json(nullptr);
  json ret = json::object();
  if (reusable)
    for (const char* f :
         {"boostback_time_s", "reentry_start_altitude_m", "reentry_end_altitude_m", "landing_burn_start_altitude_m"})
      ret[f] = flight["descent"][f];
  row["return"] = ret;
  json violations = json::array();
  for (const char* phase : {"ascent", "descent"})
    if (flight.is_object() && flight.contains(phase))
      for (const auto& x : flight[phase]["violations"])
        violations.push_back(std::string(phase) + ":" + x["constraint"].get<std::string>());
  row["violations"] = violations;
  return row;
}

// Ranked (orbit reached and landed first, then orbit reached, then by price per flight), with each reusable row's
// expendable counterpart: the variant with the same overrides but reuse.mode EXPENDABLE.
json table_of(const std::vector<study::PlannedVariant>& variants, const fs::path& out) {
  std::vector<json> rows;
  for (const auto& v : variants) rows.push_back(row_of(v, out / "variants" / v.name));
  const auto key = [](const json& overrides) {
    json k = overrides;
    k.erase("reuse.mode");
    return k.dump();
  };
  for (auto& r : rows) {
    const auto mode = r["overrides"].value("reuse.mode", std::string());
    r["expendable_counterpart"] = nullptr;
    if (mode == "EXPENDABLE" || !r["landed"].is_boolean()) continue;
    for (const auto& o : rows)
      if (o["overrides"].value("reuse.mode", std::string()) == "EXPENDABLE" &&
          key(o["overrides"]) == key(r["overrides"])) {
        json c = {{"name", o["name"]}, {"price_per_flight", o["price_per_flight"]}};
        if (r["price_per_flight"].is_number() && o["price_per_flight"].is_number())
          c["reuse_price_change_pct"] =
              100.0 * (r["price_per_flight"].get<double>() / o["price_per_flight"].get<double>() - 1.0);
        r["expendable_counterpart"] = c;
      }
  }
  // A reusable design whose first stage does not come back has not done its mission, however cheap:
  // the designs that reach the orbit and (when reusable) land come first, then those that only reach
  // the orbit, each group by price.
  const auto mission_met = [](const json& r) {
    return r["orbit_reached"] == true && (r["landed"].is_null() || r["landed"] == true);
  };
  std::stable_sort(rows.begin(), rows.end(), [&](const json& a, const json& b) {
    if (mission_met(a) != mission_met(b)) return mission_met(a);
    const bool oa = a["orbit_reached"] == true, ob = b["orbit_reached"] == true;
    if (oa != ob) return oa;
    const double pa = a["price_per_flight"].is_number() ? a["price_per_flight"].get<double>() : 1e300;
    const double pb = b["price_per_flight"].is_number() ? b["price_per_flight"].get<double>() : 1e300;
    return pa < pb;
  });
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k]["rank"] = k + 1;
  return rows;
}

std::string cell(const json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) return fmt::format("{:.10g}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

void write_tables(const json& rows, const std::string& study_file, const std::string& name, const fs::path& out) {
  std::size_t stages = 0;
  for (const auto& r : rows) stages = std::max(stages, r["stages"].size());
  const std::vector<std::string> top{"rank",          "name",    "price_per_flight",   "price_per_kg",    "currency",
                                     "year",          "gtow_kg", "inert_mass_kg",      "fairing_mass_kg", "length_m",
                                     "orbit_reached", "landed",  "landing_distance_m", "fitness"};
  const std::vector<std::string> per_stage{"thrust_vac_N", "engine_mass_kg", "propellant_mass_kg",
                                           "length_m",     "inert_mass_kg",  "tfu_cost"};
  const std::vector<std::string> ret{"boostback_time_s", "reentry_start_altitude_m", "reentry_end_altitude_m",
                                     "landing_burn_start_altitude_m"};
  std::ofstream csv(out / "study.csv");
  for (const auto& c : top) csv << c << ',';
  for (std::size_t s = 0; s < stages; ++s)
    for (const auto& c : per_stage) csv << fmt::format("stage{}_{},", s + 1, c);
  for (const auto& c : ret) csv << "return_" << c << ',';
  csv << "violations,expendable_counterpart,counterpart_price_per_flight,reuse_price_change_pct,overrides,results_"
         "dir\n";
  for (const auto& r : rows) {
    for (const auto& c : top) csv << cell(r[c]) << ',';
    for (std::size_t s = 0; s < stages; ++s)
      for (const auto& c : per_stage) csv << (s < r["stages"].size() ? cell(r["stages"][s][c]) : "") << ',';
    for (const auto& c : ret) csv << cell(r["return"].value(c, json(nullptr))) << ',';
    std::string violations, overrides;
    const auto join = [](std::string& list, const std::string& item) {  // (not "" + item: a false -Wrestrict of GCC 12)
      if (!list.empty()) list += ' ';
      list += item;
    };
    for (const auto& v : r["violations"]) join(violations, v.get<std::string>());
    for (const auto& [path, value] : r["overrides"].items()) join(overrides, path + "=" + value.get<std::string>());
    const auto& c = r["expendable_counterpart"];
    csv << violations << ',' << (c.is_null() ? "" : cell(c["name"])) << ','
        << (c.is_null() ? "" : cell(c["price_per_flight"])) << ','
        << (c.is_null() ? "" : cell(c.value("reuse_price_change_pct", json(nullptr)))) << ",\"" << overrides << "\","
        << cell(r["results_dir"]) << '\n';
  }
  const json document = {{"study", name}, {"variants", rows}};
  std::ofstream(out / "study.json") << document.dump(2) << '\n';
  std::ofstream md(out / "study.md");
  md << "# Study: " << (name.empty() ? study_file : name)
     << "\n\nMoney in thousands of each variant's currency and year (`currency`, `year` in study.csv); "
     << "ranked: the designs that reach the orbit and land (a reusable one) first, then those that only reach the "
        "orbit, each by price per flight.\n\n"
     << "| rank | variant | price per flight | price per kg | GTOW [kg] | orbit | landed | landing error [m] | vs "
        "expendable counterpart |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    const auto number = [&](const json& v, const char* f) {
      return v.is_number() ? fmt::format(fmt::runtime(f), v.get<double>()) : std::string("-");
    };
    const auto& c = r["expendable_counterpart"];
    md << fmt::format(
        "| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r["rank"].get<std::size_t>(), r["name"].get<std::string>(),
        number(r["price_per_flight"], "{:.0f}"), number(r["price_per_kg"], "{:.1f}"), number(r["gtow_kg"], "{:.0f}"),
        r["orbit_reached"] == true ? "yes" : "no",
        r["landed"].is_null() ? "-"
        : r["landed"] == true ? "yes"
                              : "no",
        number(r["landing_distance_m"], "{:.0f}"),
        c.is_null() ? std::string("-")
                    : fmt::format("{} ({})", number(c.value("reuse_price_change_pct", json(nullptr)), "{:+.1f} %"),
                                  cell(c["name"])));
  }
}

}  // namespace

StudySource read_study_file(const std::string& path) {
  return {.text = read_file(path, "--config"),
          .file = path,
          .base_dir = fs::path(path).parent_path(),
          .resume_command = "srlv study --config " + path};
}

namespace {

// Each variant's problem as a config file of its own, and its campaign, checked before any runs.
struct PreparedStudy {
  std::vector<std::unique_ptr<Campaign>> campaigns;  // null: done before a resume
  std::vector<std::size_t> todo;
  std::vector<std::string> ids, names;
};

PreparedStudy prepare_campaigns(const StudyOptions& o, const StudySource& source, const study::StudyPlan& plan,
                                const fs::path& out, bool resume) {
  const auto generations = o.generations ? o.generations : plan.generations;
  const std::string prefix = fmt::format("study-{}-{}", wire::host_name(), getpid());
  PreparedStudy p;
  p.campaigns.resize(plan.variants.size());
  for (std::size_t k = 0; k < plan.variants.size(); ++k) {
    const auto& v = plan.variants[k];
    p.names.push_back(v.name);
    const fs::path dir = out / "variants" / v.name;
    fs::create_directories(dir);
    auto config = v.config;
    if (generations) config.mutable_optimizer()->set_generations(*generations);
    std::string text;
    google::protobuf::TextFormat::PrintToString(config, &text);
    text = fmt::format("# Variant {} of the study {}: its base problem with the overrides applied.\n", v.name,
                       source.file) +
           text;
    const fs::path problem = dir / "problem.pbtxt";
    if (resume && fs::exists(problem) && read_file(problem, "--resume") != text)
      throw config::ConfigError(
          source.file, v.line, "--resume",
          "variant " + v.name + ": its problem differs from the run being resumed (--generations?)");
    if (!resume || !fs::exists(problem)) std::ofstream(problem) << text;
    if (resume && fs::exists(dir / "summary.txt")) continue;  // done
    fs::remove(dir / "error.txt");
    CampaignOptions c;
    c.config_path = problem.string();
    c.out_dir = dir.string();
    c.resume = resume && fs::exists(dir / "checkpoint.pb");
    c.source = o.evaluators == 0 ? EvaluatorSource::threads : EvaluatorSource::pool;
    c.domain = o.domain;
    c.threads = o.threads;
    c.campaign = fmt::format("{}-{}", prefix, k);
    c.command = "srlv study";
    try {
      p.campaigns[k] = std::make_unique<Campaign>(std::move(c));
    } catch (const config::ConfigError& e) {
      throw config::ConfigError(source.file, v.line, "variant " + v.name, e.what());
    }
    p.todo.push_back(k);
    p.ids.push_back(p.campaigns[k]->campaign_id());
  }
  return p;
}

// Runs the campaigns still to do, `parallel` at a time over one pool of evaluator processes (one
// partition each) or threads; returns the variants that failed, with why.
std::map<std::size_t, std::string> run_campaigns(const StudyOptions& o, PreparedStudy& p, std::size_t parallel,
                                                 const std::atomic<bool>& stop) {
  std::unique_ptr<EvaluatorProcesses> pool;
  if (o.evaluators != 0 && !p.todo.empty()) {
    use_loopback_dds_unless_configured();
    const int processes =
        o.evaluators < 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : o.evaluators;
    pool = std::make_unique<EvaluatorProcesses>(sibling_executable("srlv-evaluator"), processes, o.domain, p.ids);
  }
  StudyProgress progress(p.names, o.quiet);
  for (std::size_t k = 0; k < p.campaigns.size(); ++k)
    if (!p.campaigns[k]) progress.set_state(k, "done");
  std::mutex mutex;
  std::size_t next = 0;
  std::exception_ptr failure;
  std::map<std::size_t, std::string> errors;
  std::atomic<bool> abort{false};
  const auto worker = [&] {
    for (;;) {
      std::size_t k;
      {
        std::lock_guard lock(mutex);
        if (next == p.todo.size() || failure || stop || abort) return;
        k = p.todo[next++];
      }
      progress.set_state(k, "running");
      try {
        const auto r = p.campaigns[k]->run([&](const ProgressEvent& e) { progress.on_event(k, e); }, &stop);
        progress.set_state(k, r.interrupted ? "interrupted" : "done");
      } catch (const std::exception& e) {  // this variant fails (its reason in the tables); the others go on
        progress.set_state(k, "failed");
        std::lock_guard lock(mutex);
        errors[k] = e.what();
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        abort = true;
      }
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < std::min(parallel, std::max<std::size_t>(1, p.todo.size())); ++t)
    threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  progress.close();
  pool.reset();
  if (failure) std::rethrow_exception(failure);
  return errors;
}

}  // namespace

int run_study(const StudyOptions& o, const StudySource& source, const std::atomic<bool>& stop) {
  const std::string& study_text = source.text;
  const auto plan = study::plan_study(
      study_text, source.file, [&](const std::string& base) { return read_file(source.base_dir / base, "base"); });
  const bool resume = !o.resume_dir.empty();
  const fs::path out(resume ? o.resume_dir : o.out_dir);
  if (out.empty()) throw config::ConfigError(source.file, 0, "--out", "a study needs --out DIR (or --resume DIR)");
  if (resume && read_file(out / "study.pbtxt", "--resume") != study_text)
    throw config::ConfigError(source.file, 0, "--resume", "the study in " + out.string() + " is another study");
  fs::create_directories(out / "variants");
  if (!resume) std::ofstream(out / "study.pbtxt") << study_text;
  report::write_version_file(out);

  auto prepared = prepare_campaigns(o, source, plan, out, resume);
  if (o.dry_run) {
    for (const auto& v : plan.variants) {
      std::string overrides;
      for (const auto& [path, value] : v.overrides) overrides += fmt::format(" {}={}", path, value);
      std::cout << fmt::format("{}:{}{}\n", v.name, overrides.empty() ? " (the base)" : "", overrides);
    }
    return wire::kExitOk;
  }
  const auto errors = run_campaigns(o, prepared, static_cast<std::size_t>(plan.parallel_campaigns), stop);
  if (stop) {
    std::cerr << "interrupted: continue with " << source.resume_command << " --resume " << out.string() << '\n';
    return wire::kExitOk;
  }
  for (const auto& [k, why] : errors) {
    std::cerr << "variant " << plan.variants[k].name << " failed: " << why << '\n';
    std::ofstream(out / "variants" / plan.variants[k].name / "error.txt") << why << '\n';
  }
  const auto rows = table_of(plan.variants, out);
  write_tables(rows, source.file, plan.name, out);
  if (o.print_tables && o.json_output) {
    std::cout << read_json(out / "study.json").dump(2) << '\n';
  } else if (o.print_tables) {
    std::cout << read_file(out / "study.md", "study.md");
  }
  return errors.empty() ? wire::kExitOk : wire::kExitFailure;
}

}  // namespace srlv::coordinator
