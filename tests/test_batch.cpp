// The SIMD batch path (float lanes) must follow the scalar double reference, lane for lane.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "generator/sim/batch_runner.hpp"
#include "generator/sim/simulate.hpp"
#include "generator/util/random.hpp"

using namespace swerve;

namespace {
constexpr double deg = std::numbers::pi / 180.0;

// Random smooth profiles: a sum of sines for steer, a raised-cosine brake pulse.
struct Profile {
  double amp[3], freq[3], phase[3], b_on, b_len, b_peak;
  Input operator()(double t) const {
    double s = 0.0;
    for (int i = 0; i < 3; ++i) s += amp[i] * std::sin(freq[i] * t + phase[i]);
    double b = 0.0;
    if (t > b_on && t < b_on + b_len) b = 0.5 * b_peak * (1.0 - std::cos(2.0 * std::numbers::pi * (t - b_on) / b_len));
    return {s, b};
  }
};

Profile random_profile(Rng& rng) {
  Profile p;
  for (int i = 0; i < 3; ++i) {
    p.amp[i] = rng.uniform(0.0, 12.0 * deg);
    p.freq[i] = rng.uniform(0.1, 2.0);
    p.phase[i] = rng.uniform(0.0, 6.3);
  }
  p.b_on = rng.uniform(0.0, 2.0);
  p.b_len = rng.uniform(0.1, 3.0);
  p.b_peak = rng.uniform(0.0, 40000.0);
  return p;
}

struct Recorder {
  const std::vector<Profile>& profiles;
  std::vector<std::vector<LaneSample>> seen;
  std::vector<LaneSample> last;
  Input command(std::size_t i, double t) { return profiles[i](t); }
  bool observe(std::size_t i, const LaneSample& s) {
    seen[i].push_back(s);
    return true;
  }
  void finish(std::size_t i, const LaneSample& s) { last[i] = s; }
};

Recorder run_batch(const std::vector<Profile>& profiles, Model model, Surface surface, double speed, double step,
                   std::size_t steps, LaneKernel kernel) {
  Recorder rec{profiles, std::vector<std::vector<LaneSample>>(profiles.size()),
               std::vector<LaneSample>(profiles.size())};
  BatchRunner runner(model, VehicleConfig{}, surface, speed, step, {}, kernel);
  runner.run(profiles.size(), steps, rec);
  return rec;
}
}  // namespace

// The lanes compute in float (batch_kernel.hpp), the simulator in double:
// over 4 s of random driving on every surface and model the two stay within
// 0.08 mm, 0.9 mm/s, 4e-5 rad and 3e-3 m/s^2 of lateral acceleration (the
// largest gaps seen), far inside the search's 0.02 m margins (objective.hpp).
TEST_CASE("batch lanes follow the scalar simulator", "[batch]") {
  Rng rng(7);
  double worst_position = 0.0, worst_speed = 0.0, worst_heading = 0.0, worst_ay = 0.0;
  for (Model model : {Model::single_track, Model::double_track, Model::point}) {
    for (Surface surface : all_surfaces) {
      std::vector<Profile> profiles;
      for (int i = 0; i < 11; ++i) profiles.push_back(random_profile(rng));  // not a multiple of the width
      const double speed = rng.uniform(5.0, 40.0), step = 0.002;
      const std::size_t steps = 2000;
      const Recorder rec = run_batch(profiles, model, surface, speed, step, steps, lane_kernel());
      for (std::size_t i = 0; i < profiles.size(); ++i) {
        Simulator sim(model, VehicleConfig{}, surface, speed, step);
        for (std::size_t k = 0; k < steps; ++k) {
          const State& s = sim.state();
          const LaneSample& b = rec.seen[i][k];
          REQUIRE(b.t_s == Approx(sim.time_s()).margin(1e-12));
          worst_position = std::max({worst_position, std::abs(b.state.x_m - s.x_m), std::abs(b.state.y_m - s.y_m)});
          worst_speed =
              std::max({worst_speed, std::abs(b.state.vx_mps - s.vx_mps), std::abs(b.state.vy_mps - s.vy_mps)});
          worst_heading = std::max(worst_heading, std::abs(b.state.psi_rad - s.psi_rad));
          if (!sim.stopped() && !b.stopped) worst_ay = std::max(worst_ay, std::abs(b.ay_mps2 - sim.forces().ay_mps2));
          sim.step(profiles[i](sim.time_s() + step));
        }
        worst_position = std::max(worst_position, std::abs(rec.last[i].state.y_m - sim.state().y_m));
      }
    }
  }
  CHECK(worst_position < 5e-4);
  CHECK(worst_speed < 4e-3);
  CHECK(worst_heading < 2e-4);
  CHECK(worst_ay < 1e-2);
}

// Every kernel this CPU runs against SSE2, the baseline, on the same members:
// on another CPU a kernel it lacks is not compared, and says so.
TEST_CASE("the AVX-512, AVX2 and SSE2 kernels give identical bits", "[batch]") {
  const std::vector<LaneKernel> kernels = lane_kernels();
  for (std::string_view arch : {"avx512", "avx2"})
    if (std::none_of(kernels.begin(), kernels.end(), [&](const LaneKernel& k) { return k.name == arch; }))
      WARN("no " << arch << " on this CPU: its kernel is not compared");
  Rng rng(11);
  std::vector<Profile> profiles;
  for (int i = 0; i < 37; ++i) profiles.push_back(random_profile(rng));  // streams through every width
  for (Model model : {Model::single_track, Model::double_track, Model::point}) {
    const Recorder base = run_batch(profiles, model, Surface::wet, 25.0, 0.004, 1500, kernels.back());
    for (const LaneKernel& k : kernels) {
      INFO(k.name);
      const Recorder a = run_batch(profiles, model, Surface::wet, 25.0, 0.004, 1500, k);
      for (std::size_t i = 0; i < profiles.size(); ++i) {
        const State &x = a.last[i].state, &y = base.last[i].state;
        REQUIRE(a.seen[i].size() == base.seen[i].size());
        REQUIRE(x.x_m == y.x_m);
        REQUIRE(x.y_m == y.y_m);
        REQUIRE(x.psi_rad == y.psi_rad);
        REQUIRE(x.vx_mps == y.vx_mps);
        REQUIRE(x.vy_mps == y.vy_mps);
        REQUIRE(x.r_radps == y.r_radps);
        for (std::size_t step = 0; step < a.seen[i].size(); step += 97)
          REQUIRE(a.seen[i][step].ay_mps2 == base.seen[i][step].ay_mps2);
      }
    }
  }
}

TEST_CASE("batch: a member that reports done stops being observed", "[batch]") {
  struct StopAt {
    std::vector<int> observed = std::vector<int>(5, 0);
    std::vector<double> finished_at = std::vector<double>(5, -1.0);
    Input command(std::size_t, double) { return {}; }
    bool observe(std::size_t i, const LaneSample&) { return ++observed[i] < static_cast<int>(10 * (i + 1)); }
    void finish(std::size_t i, const LaneSample& s) { finished_at[i] = s.t_s; }
  } client;
  BatchRunner runner(Model::single_track, VehicleConfig{}, Surface::dry, 20.0, 0.01);
  runner.run(5, 1000, client);
  for (std::size_t i = 0; i < 5; ++i) {
    CHECK(client.observed[i] == static_cast<int>(10 * (i + 1)));
    CHECK(client.finished_at[i] == Approx(0.1 * (i + 1)));
  }
}

// More members than lanes, cut at different steps: each member that is done
// hands its lane to the next (batch_runner.hpp). Every member must see the
// same bits as when it runs alone, whatever lane it ran in and beside whom.
TEST_CASE("batch: members streamed through the lanes see what they see alone", "[batch]") {
  struct CutAt {
    const std::vector<Profile>& profiles;
    std::vector<std::size_t> cut;  // steps observed before the member is done (0: never)
    std::size_t offset = 0;        // member index of the first profile (a member alone)
    std::vector<std::vector<LaneSample>> seen;
    std::vector<LaneSample> last;
    Input command(std::size_t i, double t) { return profiles[i + offset](t); }
    bool observe(std::size_t i, const LaneSample& s) {
      seen[i].push_back(s);
      return cut[i + offset] == 0 || seen[i].size() < cut[i + offset];
    }
    void finish(std::size_t i, const LaneSample& s) { last[i] = s; }
  };
  Rng rng(19);
  std::vector<Profile> profiles;
  std::vector<std::size_t> cut;
  for (int i = 0; i < 29; ++i) {
    profiles.push_back(random_profile(rng));
    cut.push_back(i % 4 == 0 ? 0 : static_cast<std::size_t>(rng.uniform(1.0, 900.0)));
  }
  const std::size_t steps = 800, n = profiles.size();
  BatchRunner runner(Model::single_track, VehicleConfig{}, Surface::snow, 22.0, 0.008);
  CutAt all{profiles, cut, 0, std::vector<std::vector<LaneSample>>(n), std::vector<LaneSample>(n)};
  runner.run(n, steps, all);
  for (std::size_t i = 0; i < n; ++i) {
    CutAt one{profiles, cut, i, std::vector<std::vector<LaneSample>>(1), std::vector<LaneSample>(1)};
    runner.run(1, steps, one);
    const std::size_t expected = cut[i] == 0 ? steps : std::min(cut[i], steps);
    REQUIRE(all.seen[i].size() == expected);
    REQUIRE(one.seen[0].size() == expected);
    for (std::size_t k = 0; k < expected; ++k) {
      REQUIRE(all.seen[i][k].t_s == one.seen[0][k].t_s);
      REQUIRE(all.seen[i][k].state.y_m == one.seen[0][k].state.y_m);
      REQUIRE(all.seen[i][k].state.vx_mps == one.seen[0][k].state.vx_mps);
      REQUIRE(all.seen[i][k].applied.brake_n == one.seen[0][k].applied.brake_n);
      REQUIRE(all.seen[i][k].ay_mps2 == one.seen[0][k].ay_mps2);
    }
    REQUIRE(all.last[i].t_s == one.last[0].t_s);
    REQUIRE(all.last[i].state.x_m == one.last[0].state.x_m);
    REQUIRE(all.last[i].state.psi_rad == one.last[0].state.psi_rad);
    REQUIRE(all.last[i].applied.steer_rad == one.last[0].applied.steer_rad);
    REQUIRE(all.last[i].stopped == one.last[0].stopped);
  }
}

TEST_CASE("batch: with no steps every member ends where it starts", "[batch]") {
  struct Count {
    std::vector<double> finished_x = std::vector<double>(11, -1.0);
    Input command(std::size_t, double) { return {}; }
    bool observe(std::size_t, const LaneSample&) { return true; }
    void finish(std::size_t i, const LaneSample& s) { finished_x[i] = s.state.x_m; }
  } client;
  BatchRunner runner(Model::single_track, VehicleConfig{}, Surface::dry, 20.0, 0.01);
  runner.run(11, 0, client);
  for (double x : client.finished_x) CHECK(x == 0.0);
}

TEST_CASE("float lanes' sin, cos and tan are within a few float ulps of the double ones", "[batch]") {
  using B = xsimd::batch<float, xsimd::sse2>;
  Rng rng(3);
  double worst_sincos = 0.0, worst_tan = 0.0;
  for (int k = 0; k < 20000; ++k) {
    alignas(16) float x[B::size], s[B::size], c[B::size], t[B::size];
    for (float& v : x) v = static_cast<float>(rng.uniform(-100.0, 100.0));
    if (k % 2)
      for (float& v : x) v *= 0.012f;  // half the draws where the steer and the slip live
    B bs, bc;
    lane::sincos(B::load_aligned(x), bs, bc);
    bs.store_aligned(s);
    bc.store_aligned(c);
    lane::tan(B::load_aligned(x), bs, bc).store_aligned(t);
    for (std::size_t j = 0; j < B::size; ++j) {
      const double xd = x[j];
      worst_sincos = std::max({worst_sincos, std::abs(s[j] - std::sin(xd)), std::abs(c[j] - std::cos(xd))});
      if (std::abs(xd) < 1.2) worst_tan = std::max(worst_tan, std::abs(t[j] - std::tan(xd)) / std::abs(std::tan(xd)));
    }
  }
  CHECK(worst_sincos < 2e-7);  // float's half-ulp at 1 is 6e-8
  CHECK(worst_tan < 5e-7);
}
