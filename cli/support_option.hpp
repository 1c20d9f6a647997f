#pragma once
// The --support option shared by the moment commands.
#include <string>

#include "commands.hpp"
#include "polyseg/pbe/realizability.hpp"

namespace polyseg::cli {

/// "half-line" | "real-line" | "interval:a,b"; throws UsageError listing the forms.
pbe::Support parse_support(const std::string& text);
std::string describe(const pbe::Support& support);

}  // namespace polyseg::cli
