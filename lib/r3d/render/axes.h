// The coordinate axes (--axes, axes(length)): red x, green y, blue z as in OpenSCAD, the
// positive halves solid and the negative halves dashed, each labelled X, Y or Z (about 12
// output pixels tall, in shapes the caller gives: render/ has no fonts) past its positive end.
// They are drawn as thin ribbons facing the viewer, about 1.5 output pixels wide at every
// depth, so they go through the same Z-buffer as the scene (hidden where a surface is in
// front) and into the id AOV. They are lit by nothing (ambient 1, no diffuse or specular:
// exactly their colour) and cast no shadows.
#pragma once

#include "r3d/render/view.h"
#include "r3d/scene/scene.h"

#include <functional>
#include <string>
#include <vector>

namespace r3d {

// The shape of an axis label ("X", "Y" or "Z"): a flat mesh at z = 0, capital height about 1,
// centred on the origin (text::label_mesh). It may throw r3d::Error: that axis goes unlabelled.
using AxisLabel = std::function<Mesh(const std::string& letter)>;

// Ribbon objects (and their letters, when `label` is set) for axes `length` long each way from
// the origin, seen by a resolved camera on an image `height` samples high (width = height *
// aspect); `pixel` is the width of an output pixel in samples.
std::vector<Object> axes_objects(double length, const Camera& camera, double aspect, int width, int height,
                                 double pixel, const AxisLabel& label);

// The length --axes draws: a little beyond the scene's farthest extent along any axis.
double default_axes_length(const Bounds& bounds);

// The length of the axes a render draws (0: none): the scene's axes(), else the default for its
// bounds when the options ask for axes.
double axes_length(const Scene& scene, const Bounds& bounds, bool asked);

// The view with the axes' ends kept within the camera's depth range (their letters, past the
// ends, may still be clipped as before).
ViewOptions view_with_axes(ViewOptions view, double length);

}  // namespace r3d
