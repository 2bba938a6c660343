// The units DAVE-ML files write (S-119 Annex: "ft_s", "slugft2", "deg", "nd", ...) as factors to
// SI: value_SI = value * factor. Only what crosses the flight model's boundary needs a known
// unit; a model's internal variables keep whatever the author wrote ("h_nmi", "s_r").
// Temperatures in degrees Rankine convert by ratio (absolute scales only).
#pragma once

#include <optional>
#include <string_view>

namespace fvss::fdm::daveml {

std::optional<double> si_factor(std::string_view units);

// Both units measure the same thing (for connecting one model's output to another's input).
bool same_quantity(std::string_view a, std::string_view b);

}  // namespace fvss::fdm::daveml
