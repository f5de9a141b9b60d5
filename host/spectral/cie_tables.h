// Embedded CIE data tables (values in cie_tables.cpp, with their sources).
#pragma once

#include <array>
#include <cstddef>

namespace spectrace::cie {

struct Cmf1931Row {
    double x, y, z;
};

// CIE 1931 2-degree colour-matching functions at 1 nm from 360 to 830 nm.
constexpr double kCmfFirstNm = 360.0;
constexpr std::size_t kCmfCount = 471;
extern const std::array<Cmf1931Row, kCmfCount> kCmf1931;

// CIE standard illuminant D65 at 5 nm from 300 to 830 nm (100 at 560 nm).
constexpr double kD65FirstNm = 300.0;
constexpr double kD65StepNm = 5.0;
constexpr std::size_t kD65Count = 107;
extern const std::array<double, kD65Count> kD65;

}  // namespace spectrace::cie
