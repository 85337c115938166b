#pragma once
// State and input of the planar vehicle models, as templates over the lane type
// (double, or an xsimd batch holding one value per optimiser member).

namespace swerve {

// Ground frame X forward along the road, Y to the left; velocities in the body frame.
template <class T>
struct BasicState {
  T x_m{}, y_m{}, psi_rad{};
  T vx_mps{}, vy_mps{}, r_radps{};
};

// What reaches the road wheels: after actuator limits and delay.
template <class T>
struct BasicInput {
  T steer_rad{};
  T brake_n{};
};

// Tyre and body quantities behind a derivative: what the outputs and plots show.
template <class T>
struct BasicForces {
  T alpha_f_rad{}, alpha_r_rad{};
  T fz_f_n{}, fz_r_n{};
  T fx_f_n{}, fx_r_n{};
  T fy_f_n{}, fy_r_n{};
  T ax_mps2{}, ay_mps2{};  // body-frame accelerations of the CG
};

using State = BasicState<double>;
using Input = BasicInput<double>;
using Forces = BasicForces<double>;

}  // namespace swerve
