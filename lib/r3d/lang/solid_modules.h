// The file-reading solids (internal to lang/): surface(), import() and the DXF functions,
// (and the DXF drawing of the extrusions' file= argument),
// registered by add_solid_modules (builtins_solids.cpp).
#pragma once

#include "r3d/lang/evaluator.h"

#include <string>

namespace r3d::lang {

// A data file named in a scene: relative names are taken from the folder of the file that
// names it (as OpenSCAD's import() and surface() do). Noted as read (EvalResult::files).
std::string data_file_path(const std::string& name, const SourceLoc& from);

// linear_extrude(file=...) and rotate_extrude(file=...), deprecated in OpenSCAD but accepted
// with its warning: the DXF drawing (layer, origin, scale as import() takes them) is the shape.
Polygon2d extrude_file_shape(ModuleCall& c, const Value& file, const Value& layer, const Value& origin,
                             const Value& scale);

csg::NodePtr m_surface(ModuleCall& c);
csg::NodePtr m_import(ModuleCall& c);
Value f_dxf_dim(FunctionCall& c);
Value f_dxf_cross(FunctionCall& c);

}  // namespace r3d::lang
