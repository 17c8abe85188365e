// cad_common.hpp: what the IGES and STEP writers share — the real-number text both formats
// accept, and the length units.
//
// cad_real: the shortest text that parses back to the same double (io::append_number), made
//           a valid IGES/STEP real: it always has a decimal point and an upper-case exponent
//           ("1" → "1.0", "1e-05" → "1.0E-05", "-0" → "0.0"). Locale-free, lossless.
// CadUnit:  --units mm|um|m|in|ft as IGES 5.3 units flag and name (Global section fields 14,
//           15) and as the STEP length unit.
#pragma once

#include "scanpath/fit/bspline.hpp"

#include <string>

namespace scanpath::fit {

void append_cad_real(std::string& out, double v);
std::string cad_real(double v);

struct CadUnit {
    int iges_flag = 2;            // 1 inch, 2 mm, 4 ft, 6 m, 9 µm
    std::string iges_name = "MM"; // Hollerith text of field 15
    std::string si_prefix;        // STEP SI_UNIT prefix (".MILLI.", "$", ".MICRO."), empty: none
    double mm_per_unit = 1.0;     // for a CONVERSION_BASED_UNIT (in, ft)
    std::string conversion_name;  // "INCH", "FOOT" (STEP), empty for SI units
};

// The largest |coordinate| of the control points (the model size the files' resolution and
// uncertainty are relative to); at least 1e-300.
double max_coordinate(const Surface& s);

// Throws UsageError for names other than mm, um, m, in, ft.
CadUnit cad_unit(const std::string& units);

} // namespace scanpath::fit
