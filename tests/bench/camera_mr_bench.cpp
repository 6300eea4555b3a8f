// Speed of the per-frame camera work at 640×480 on one core: flashlight tracking, and
// mixed-reality shadow detection (Canny band + region growing + soft border + ρ). The issue
// asks for ≥ 30 frames/s for each. Run: build/tests/bench/camera_mr_bench
// (taskset -c 0 pins it to one core; OpenCV is held to one thread here either way).
#include <benchmark/benchmark.h>

#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/flashlight_tracker.h"
#include "camera/synthetic_scene.h"
#include "mr/plate_compositor.h"
#include "mr/shadow_detection.h"
#include "reference/scene_view.h"

namespace {

using namespace hatchlight;

void BM_TrackFlashlight_640x480(benchmark::State& state) {
  cv::setNumThreads(1);
  const camera::SyntheticScene scene({});
  std::vector<cv::Mat> frames;
  for (int i = 0; i < 30; ++i) {
    camera::SyntheticFrame frame = scene.render(i);
    if (!frame.bgr.empty()) frames.push_back(frame.bgr);
  }
  camera::FlashlightTracker tracker({});
  std::int64_t t_ns = 0;
  std::size_t i = 0;
  for (auto _ : state) {
    camera::TrackerUpdate update = tracker.process(frames[i++ % frames.size()], t_ns += 33'333'333);
    benchmark::DoNotOptimize(update);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TrackFlashlight_640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

// Detection works in a window around the estimate (7 bands beyond its bounding box), so its
// cost follows the shadows' extent. Arg 0: the shared photo 0353.jpg (640×480, shadows over
// 4 % of it, hand-labelled mask), skipped without the data; arg 1: a generated 640×480 photo
// with shadows in two opposite corners, so the window is the whole frame (the worst case).
// The estimate is the truth moved (6, −5) px and dilated 3 px, as in the evaluation.
void BM_DetectShadow_640x480(benchmark::State& state) {
  cv::setNumThreads(1);
  const std::filesystem::path dir = std::filesystem::path(HATCHLIGHT_SHARED_DATA_DIR) / "shadows";
  cv::Mat photo;
  cv::Mat truth;
  if (state.range(0) == 0) {
    photo = cv::imread((dir / "images" / "0353.jpg").string(), cv::IMREAD_COLOR);
    truth = cv::imread((dir / "masks" / "0353.png").string(), cv::IMREAD_GRAYSCALE);
    if (photo.empty() || truth.empty() || photo.size() != cv::Size(640, 480)) {
      state.SkipWithError("../shared/data/shadows/images/0353.jpg (640x480) not present");
      return;
    }
    state.SetLabel("0353.jpg");
  } else {
    photo = cv::Mat(480, 640, CV_8UC3);
    cv::randu(photo, cv::Scalar::all(100), cv::Scalar::all(200));
    truth = cv::Mat::zeros(480, 640, CV_8UC1);
    cv::circle(truth, {90, 80}, 60, 255, cv::FILLED);
    cv::rectangle(truth, cv::Rect(450, 300, 170, 160), 255, cv::FILLED);
    photo.setTo(cv::Scalar(60, 70, 80), truth);
    state.SetLabel("generated, whole-frame window");
  }
  cv::Mat estimate;
  const cv::Mat move = (cv::Mat_<double>(2, 3) << 1, 0, 6, 0, 1, -5);
  cv::warpAffine(truth >= 128, estimate, move, truth.size(), cv::INTER_NEAREST);
  cv::dilate(estimate, estimate, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
  for (auto _ : state) {
    mr::ShadowDetection detection = mr::detect_shadow(photo, estimate);
    benchmark::DoNotOptimize(detection);
  }
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DetectShadow_640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The whole per-frame plate work of mode=mixed at 640×480 on the shipped tabletop scene: the
// real-shadow estimate (a ray cast of the real geometry, redone only when the light moved),
// detection, ρ per material, the plate's buffers. Arg 0: the light still (the estimate is
// reused); arg 1: the light moving every frame (a visitor's flashlight or knob). The ray cast
// uses every core it is given: pin with taskset -c 0 for one core.
void BM_CompositePlate_640x480(benchmark::State& state) {
  cv::setNumThreads(1);
  reference::SceneView view = reference::open_scene_view({"mixed/tabletop", {}, 640, 480});
  mr::PlateCompositor compositor(view.scene, 640.0f / 480.0f);
  cv::Mat photo(480, 640, CV_8UC3);
  cv::randu(photo, cv::Scalar::all(150), cv::Scalar::all(200));
  compositor.composite(photo, view.light);
  photo.setTo(cv::Scalar(70, 80, 90), compositor.estimate());  // the real shadows where expected
  reference::ReferenceLight light = view.light;
  for (auto _ : state) {
    if (state.range(0) == 1) light.pose.position_m.x += 1e-3f;
    scene::Plate plate = compositor.composite(photo, light);
    benchmark::DoNotOptimize(plate);
  }
  state.SetLabel(state.range(0) == 0 ? "light still" : "light moving");
  state.counters["frames_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CompositePlate_640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
