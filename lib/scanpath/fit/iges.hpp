// iges.hpp: an IGES 5.3 file holding one rational B-spline surface (entity 128, form 0).
//
// Input:   s      the surface (valid clamped knots, weights > 0, finite coordinates)
//          unit   the model's length unit (Global section fields 14, 15)
//          name   product and file name text in the Global section (printable ASCII)
// Output:  the whole file: Start, Global, Directory Entry, Parameter Data and Terminate
//          sections in 80-column records (docs/surface-fit.md shows the layout).
// Layout:  Global and Parameter fields are never split across records; Hollerith counts are
//          the strings' byte counts; each knot is written from its double by cad_real, so
//          repeated knots have identical text; nothing follows the record delimiter ';'.
//          PROP3 = 1 (polynomial) when every weight is equal, else 0 (rational); weights and
//          control points in the order of the standard (u index fastest).
// Determinism: no date, host or version in the file: the Global dates are the fixed
//          placeholder 19700101.000000.
// Ref:     Initial Graphics Exchange Specification 5.3 (1996), §2.2 (file structure),
//          §4.24 (entity 128).
#pragma once

#include "scanpath/fit/bspline.hpp"
#include "scanpath/fit/cad_common.hpp"

#include <string>

namespace scanpath::fit {

std::string write_iges(const Surface& s, const CadUnit& unit, const std::string& name);

} // namespace scanpath::fit
