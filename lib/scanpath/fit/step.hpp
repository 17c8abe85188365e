// step.hpp: an ISO 10303-21 (STEP AP214, automotive_design schema) file holding one
// B-spline surface.
//
// Input:   s, unit, name as for write_iges.
// Output:  the whole file. The surface is a B_SPLINE_SURFACE_WITH_KNOTS (distinct knots with
//          their multiplicities), written as the complex entity with RATIONAL_B_SPLINE_SURFACE
//          when the weights differ; it is the only item of a GEOMETRIC_SET in a
//          GEOMETRICALLY_BOUNDED_SURFACE_SHAPE_REPRESENTATION of one product, with the length
//          unit of `unit` (SI millimetre, micrometre, metre, or a conversion-based inch/foot)
//          and radians.
// Determinism: no date, host or version: FILE_NAME's time stamp is 1970-01-01T00:00:00.
// Ref:     ISO 10303-21 (exchange structure), ISO 10303-42 (geometry: b_spline_surface).
#pragma once

#include "scanpath/fit/bspline.hpp"
#include "scanpath/fit/cad_common.hpp"

#include <string>

namespace scanpath::fit {

std::string write_step(const Surface& s, const CadUnit& unit, const std::string& name);

} // namespace scanpath::fit
