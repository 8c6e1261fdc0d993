// The blob rules of paper 5.1.1 that turn colour blobs into a ball and goals: size, density,
// shape, and the centre of mass relative to the horizon.
#pragma once

#include "primitives/vision/colour_table.hpp"
#include "primitives/vision/detection.hpp"
#include "primitives/vision/image.hpp"
#include "primitives/vision/detector_params.hpp"
#include "primitives/vision/horizon.hpp"
#include "primitives/vision/segmentation.hpp"

namespace activa::perception {

// Why a blob is not the ball; Ok when it is one. Exposed so tests and tools can say why.
enum class BallVerdict { Ok, TooSmall, TooBig, TooSparse, NotRound, AboveHorizon, AmidUnknown, TooSmallForRow };

BallVerdict judge_ball(const Blob& b, const ClassImage& img, const Horizon& hz, const DetectorParams& p);
bool judge_goal(const Blob& b, const Horizon& hz, const DetectorParams& p);
bool judge_any_ball(const Blob& b, const ClassImage& img, const Horizon& hz, const DetectorParams& p);

// Every ball among the orange blobs (any_ball: among all non-green blobs) into `out`, biggest
// first; returns how many (at most out.size()).
int detect_balls(std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz, const DetectorParams& p,
                 bool any_ball, std::span<Detection> out);

// The goal of one colour: the biggest passing blob merged with the passing blobs beside it at
// the same height (a crossbar out of view leaves two separate posts), plus its post bottoms.
Detection detect_goal(ColourClass cls, std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz,
                      const DetectorParams& p);
// Subsampling leaves a post's foot one cell (step_y pixels) uncertain; at 3 m that is ~7 cm on
// the ground. This moves each foot of a goal with posts_visible to the lowest full-resolution
// row of the goal's colour below it (a few pixels around the foot's column are read).
void refine_post_feet(Detection& goal, const YuyvView& img, const ColourTable& table, int step_y);

}  // namespace activa::perception
