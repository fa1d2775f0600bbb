// The parts of the mocaman module, each bound by its own file.
#pragma once
#include <pybind11/pybind11.h>

namespace mocaman::python {

void bindRun(pybind11::module_& m);         // run(): one scenario, like `mocaman run`
void bindSim(pybind11::module_& m);         // Sim: the same run stepped from Python
void bindTables(pybind11::module_& m);      // sweep(), experiment(): their output directories
void bindController(pybind11::module_& m);  // Controller: the robot-side controller alone

}  // namespace mocaman::python
