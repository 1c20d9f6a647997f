#pragma once
// Umbrella header of the rheology library.
#include "polyseg/rheology/chute_column.hpp"
#include "polyseg/rheology/errors.hpp"
#include "polyseg/rheology/flow_regime.hpp"
#include "polyseg/rheology/fully_developed.hpp"
#include "polyseg/rheology/momentum.hpp"
#include "polyseg/rheology/mu_i.hpp"
#include "polyseg/rheology/status.hpp"
