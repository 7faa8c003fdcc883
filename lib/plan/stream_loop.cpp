#include "plan/stream_loop.hpp"

#include <memory>
#include <vector>

#include "core/signals.hpp"
#include "io/source.hpp"

namespace sslkit::plan {

int run_plan_stream(Controller& controller, const StreamLoopOptions& opt) {
  auto in = MessageSource::open(opt.in, {}, "--in");
  std::unique_ptr<MessageSource> ref_in;
  if (!opt.referee.empty()) {
    SourceOptions so;
    so.kind = DatagramKind::kReferee;
    ref_in = MessageSource::open(opt.referee, so, "--referee");
  }
  SinkOptions sk;
  sk.format = parse_format(opt.format);
  sk.out.file.refuse_inputs = {opt.in};
  auto out = MessageSink::open(opt.out, sk, "-o");
  std::vector<MessageSource*> srcs{in.get()};
  if (ref_in) srcs.push_back(ref_in.get());

  Referee referee;
  bool have_referee = false;
  std::uint64_t seq = 0;
  Envelope env, o;
  while (!stop_requested()) {
    int i = poll_sources(srcs, 100);
    if (i == kAllEnded) break;
    // The world stream decides when we are done: a referee endpoint alone keeps no loop alive.
    if (i < 0) {
      if (in->ended()) break;
      continue;
    }
    if (srcs[static_cast<std::size_t>(i)]->next(env, 0) != MessageSource::Status::kMessage) {
      if (in->ended()) break;
      continue;
    }
    if (env.has_referee()) {
      referee = env.referee();
      have_referee = true;
      continue;
    }
    if (!env.has_world()) continue;
    Controller::Output r = controller.step(env.world(), have_referee ? &referee : nullptr, env.world().t());
    o.Clear();
    o.set_t_ns(env.t_ns());
    o.set_source(opt.source);
    o.set_seq(seq++);
    *o.mutable_commands() = r.commands;
    out->write(o);
    for (const Plan& p : r.plans) {
      o.Clear();
      o.set_t_ns(env.t_ns());
      o.set_source(opt.source);
      o.set_seq(seq++);
      *o.mutable_plan() = p;
      out->write(o);
    }
  }
  out->commit();
  bool damaged = in->damaged() || (ref_in && ref_in->damaged());
  return damaged ? 1 : 0;
}

}  // namespace sslkit::plan
