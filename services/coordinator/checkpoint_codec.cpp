#include "checkpoint_codec.hpp"

#include "config_identity.hpp"
#include "durable_file.hpp"

namespace srlv::coordinator {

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

checkpoint::Checkpoint checkpoint_message(const optim::Archipelago& a, const CheckpointHeader& header) {
  checkpoint::Checkpoint c;
  c.set_config_hash(wire::config_identity(header.config_text));
  c.set_config_sha256(wire::config_sha256(header.config_text));
  c.set_seed(header.seed);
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
  c.set_generations_csv_bytes(header.csv_bytes);
  c.set_elapsed_s(header.elapsed_s);
  return c;
}

void write_checkpoint(const std::filesystem::path& dir, const optim::Archipelago& a, const CheckpointHeader& header) {
  write_file_durably(dir / "checkpoint.pb", checkpoint_message(a, header).SerializeAsString());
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

checkpoint::GenerationRecord generation_record(const optim::Archipelago& a) {
  checkpoint::GenerationRecord record;
  record.set_generation(a.generation());
  for (const auto& island : a.islands()) {
    auto* i = record.add_islands();
    for (const auto& m : island.population()) *i->add_population() = member_message(m);
    i->set_generation(island.generation());
    i->set_evaluations(island.evaluations());
  }
  return record;
}

}  // namespace srlv::coordinator
