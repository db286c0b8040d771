#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace passo {

// The gait summary as CSV cells, read from the analysis JSON's "summary" object so that the JSON, the
// report's summary CSV and a cohort's summary CSV carry the same numbers (one number, one source).
// Units are in the column names; numbers are locale-independent; a missing value is an empty cell.
// `symmetry` is the analysis JSON's "symmetry" (both feet, or the lower back's steps by side): each
// compared parameter's left and right means and symmetry index (`stride_length_m_left`,
// `stride_length_m_right`, `stride_length_si_pct`, ...); empty cells without it.
std::string summaryCsvHeader();
std::string summaryCsvCells(const nlohmann::ordered_json& summary,
                            const nlohmann::ordered_json& symmetry = nlohmann::ordered_json());

// One quoted CSV cell (RFC 4180): for free text such as a file name or an error message.
std::string csvText(const std::string& text);

}  // namespace passo
