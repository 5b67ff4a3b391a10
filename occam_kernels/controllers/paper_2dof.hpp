#pragma once
// The paper's controller as a registered kernel (program::Controller): the 2-DOF inverse-
// dynamics (computed-torque) law of §4.1, (e1)-(e21), with its robot, trajectory and options
// as parameters. Everything a mapping or a report needs of it is declared here.
#include <memory>

#include "emulator/program/controller.hpp"
#include "occam_kernels/controllers/controller_2dof.hpp"

namespace t800emu::kernels {

class Paper2Dof final : public program::Controller {
 public:
  static constexpr const char* kName = "paper-2dof";
  std::string name() const override { return kName; }
  std::string doc() const override;
  std::vector<program::ParameterSpec> parameters() const override;
  void check(const program::ParameterValues& v, const net::Topology& t) const override;
  program::ControllerShape shape(const program::ParameterValues& v) const override;
  program::Precision precision(const program::ParameterValues& v) const override;
  std::string description(const program::ParameterValues& v) const override;
  std::vector<std::pair<std::string, std::string>> settings(const program::ParameterValues& v) const override;
  std::unique_ptr<program::ControllerInstance<float>> create_real32(occam::Process& p, t800::MemoryConfig m,
                                                                    const program::ParameterValues& v) const override;
  std::unique_ptr<program::ControllerInstance<double>> create_real64(occam::Process& p, t800::MemoryConfig m,
                                                                     const program::ParameterValues& v) const override;
  std::unique_ptr<program::Plant> plant(const program::ParameterValues& v, double period_s) const override;

  // The typed readings of a parameter set (also for tests).
  static RobotParameters robot(const program::ParameterValues& v);
  static ControllerOptions options(const program::ParameterValues& v);
};

}  // namespace t800emu::kernels
