// casedef/floatings/floating linearvel, angularvel, linearforce, angularforce: a body's
// imposed velocity or external force over time, as GenCase's case template writes them:
//   <linearvel> <vel time="0" x="1" z="none"/> ... </linearvel>     (inline rows), or
//   <linearvel file="FileLinear.csv"/>                               (rows "time x y z")
// angularvel's rows are <vel>, the forces' <force>. A component that is absent or "none"
// is free (velocity) or no force; times may repeat (a jump) but not go back. DualSPHysics
// reads them with its JLinearValue; Surge keeps them as a VectorSeries (core).
#pragma once

#include "xml_read.hpp"

#include "surge/core/vector_series.hpp"

namespace surge::gencase {

// `e` is the linearvel/angularvel/linearforce/angularforce element; `row` its rows' name
// ("vel" or "force"). A data file is found relative to the XML's folder (ctx.dir). Every
// problem is a one-line InputError naming the file, line and element.
VectorSeries read_floating_series(const xml::Ctx& ctx, const xml::Elem* e, const char* row);

}  // namespace surge::gencase
