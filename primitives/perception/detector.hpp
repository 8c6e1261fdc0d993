// The blob rules of paper 5.1.1 that turn colour blobs into a ball and goals: size, density,
// shape, and the centre of mass relative to the horizon.
#pragma once

#include "primitives/perception/detection.hpp"
#include "primitives/perception/detector_params.hpp"
#include "primitives/perception/horizon.hpp"
#include "primitives/perception/segmentation.hpp"

namespace activa::perception {

// Why a blob is not the ball; Ok when it is one. Exposed so tests and tools can say why.
enum class BallVerdict { Ok, TooSmall, TooBig, TooSparse, NotRound, AboveHorizon };

BallVerdict judge_ball(const Blob& b, const ClassImage& img, const Horizon& hz, const DetectorParams& p);
bool judge_goal(const Blob& b, const Horizon& hz, const DetectorParams& p);
bool judge_any_ball(const Blob& b, const ClassImage& img, const Horizon& hz, const DetectorParams& p);

// Best ball among the orange blobs (the biggest that passes the rules).
Detection detect_ball(std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz, const DetectorParams& p);
// The goal of one colour: the biggest passing blob merged with the passing blobs beside it at
// the same height (a crossbar out of view leaves two separate posts), plus its post bottoms.
Detection detect_goal(ColourClass cls, std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz,
                      const DetectorParams& p);
Detection detect_any_ball(std::span<const Blob> blobs, const ClassImage& img, const Horizon& hz, const DetectorParams& p);

}  // namespace activa::perception
