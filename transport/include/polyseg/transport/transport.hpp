#pragma once
// Umbrella header of the transport library.
#include "polyseg/transport/advection_scheme.hpp"
#include "polyseg/transport/closure_parameters.hpp"
#include "polyseg/transport/diffusivity.hpp"
#include "polyseg/transport/grid.hpp"
#include "polyseg/transport/local_state.hpp"
#include "polyseg/transport/segregation_velocity.hpp"
#include "polyseg/transport/state.hpp"
#include "polyseg/transport/transport_operator.hpp"
