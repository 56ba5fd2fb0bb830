// Camera moves of the viewer, all about the camera's target (the orbit centre): orbit (turn
// the eye about the target, around the camera's up for horizontal motion and its right axis
// for vertical motion), pan (move eye and target together in the image plane) and zoom
// (perspective: the eye's distance to the target; orthographic: the view height). Angles in
// degrees, distances as a share of the view so the feel does not depend on the scene's units.
#pragma once

#include <volfuse/camera.hpp>

namespace volfuse::viewer {

// Turns the eye about the target: `yaw` about the camera's up axis, `pitch` about its right
// axis (positive: the eye goes up). The up vector turns with the eye, so the view never flips.
Camera orbit_camera(const Camera& camera, double yaw_deg, double pitch_deg);

// Moves eye and target by (dx, dy) times the view's height at the target (dx to the right,
// dy upwards in the image): a drag of the image's height moves by one view height.
Camera pan_camera(const Camera& camera, double dx, double dy);

// Scales the eye's distance to the target (perspective) or the view height (orthographic) by
// `factor` (> 0; below 1 comes closer).
Camera zoom_camera(const Camera& camera, double factor);

// The view's full height in world units at the target.
double view_height_at_target(const Camera& camera);

} // namespace volfuse::viewer
