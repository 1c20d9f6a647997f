#pragma once
// Umbrella header of the output writers.
#include "polyseg/output/csv_writer.hpp"
#include "polyseg/output/errors.hpp"
#include "polyseg/output/vtk_writer.hpp"
