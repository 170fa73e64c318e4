// Google Benchmark suite of poecal: forward kinematics and the identification
// Jacobian per pose, one identification per data size and method, the whole
// in-process calibrate flow, and the heap that identify needs.
//
// Run: build/release/tests/bench/poecal_bench --benchmark_min_time=0.2
// (benchmark 1.7 takes min_time as plain seconds). Never run by ctest.

#include "poecal/core/kinematics.hpp"
#include "poecal/core/measurement.hpp"
#include "poecal/core/minimal_model.hpp"
#include "poecal/core/model.hpp"
#include "poecal/core/random.hpp"
#include "poecal/estimate/calibration.hpp"
#include "poecal/estimate/identification.hpp"
#include "poecal/estimate/simulation.hpp"
#include "poecal/io/measurement_csv.hpp"
#include "poecal/io/model_file.hpp"
#include "poecal/pipeline/result_record.hpp"

#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include <malloc.h>
#include <unistd.h>

// ---------------------------------------------------------------------------
// Heap accounting. Eigen allocates its dynamic matrices with std::malloc, not
// operator new, so a replaced operator new would miss most of the memory
// identify uses. This binary (only) interposes the C allocator instead and
// forwards to glibc's own entry points; every operator new ends up here too.
// Live bytes are counted as malloc_usable_size, which is what free gives back.
// Valgrind cannot run a binary that replaces malloc this way: for callgrind,
// configure with -DPOECAL_BENCH_COUNT_HEAP=OFF (the heap counters then vanish).

#ifndef POECAL_BENCH_COUNT_HEAP
#define POECAL_BENCH_COUNT_HEAP 1
#endif

namespace {
constexpr bool kCountHeap = POECAL_BENCH_COUNT_HEAP != 0;
std::atomic<std::int64_t> g_live_bytes{0};
std::atomic<std::int64_t> g_peak_bytes{0};
std::atomic<std::int64_t> g_allocations{0};
}  // namespace

#if POECAL_BENCH_COUNT_HEAP
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* __libc_valloc(std::size_t size);
void* __libc_pvalloc(std::size_t size);
void __libc_free(void* ptr);
}

namespace {

void note_allocation(void* ptr) {
  if (!ptr) return;
  const auto size = static_cast<std::int64_t>(malloc_usable_size(ptr));
  const std::int64_t live = g_live_bytes.fetch_add(size, std::memory_order_relaxed) + size;
  std::int64_t peak = g_peak_bytes.load(std::memory_order_relaxed);
  while (live > peak && !g_peak_bytes.compare_exchange_weak(peak, live, std::memory_order_relaxed)) {
  }
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}

void note_release(void* ptr) {
  if (ptr) g_live_bytes.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(ptr)), std::memory_order_relaxed);
}

}  // namespace

extern "C" {

void* malloc(std::size_t size) noexcept {
  void* p = __libc_malloc(size);
  note_allocation(p);
  return p;
}

void* calloc(std::size_t count, std::size_t size) noexcept {
  void* p = __libc_calloc(count, size);
  note_allocation(p);
  return p;
}

void* realloc(void* ptr, std::size_t size) noexcept {
  const auto old_size = ptr ? static_cast<std::int64_t>(malloc_usable_size(ptr)) : 0;
  void* p = __libc_realloc(ptr, size);
  if (p || size == 0) g_live_bytes.fetch_sub(old_size, std::memory_order_relaxed);  // old block gone
  note_allocation(p);
  return p;
}

void free(void* ptr) noexcept {
  note_release(ptr);
  __libc_free(ptr);
}

void* memalign(std::size_t alignment, std::size_t size) noexcept {
  void* p = __libc_memalign(alignment, size);
  note_allocation(p);
  return p;
}

void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  void* p = __libc_memalign(alignment, size);
  note_allocation(p);
  return p;
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return 22;  // EINVAL
  void* p = __libc_memalign(alignment, size);
  if (!p) return 12;  // ENOMEM
  note_allocation(p);
  *out = p;
  return 0;
}

void* valloc(std::size_t size) noexcept {
  void* p = __libc_valloc(size);
  note_allocation(p);
  return p;
}

void* pvalloc(std::size_t size) noexcept {
  void* p = __libc_pvalloc(size);
  note_allocation(p);
  return p;
}

}  // extern "C"
#endif  // POECAL_BENCH_COUNT_HEAP

namespace {

using namespace poecal;

/// Heap use from construction on: allocations made and the most bytes live at
/// once above the bytes live at construction.
class HeapWatch {
 public:
  HeapWatch()
      : base_(g_live_bytes.load(std::memory_order_relaxed)),
        allocations_(g_allocations.load(std::memory_order_relaxed)) {
    g_peak_bytes.store(base_, std::memory_order_relaxed);
  }
  double peak_bytes() const { return static_cast<double>(g_peak_bytes.load(std::memory_order_relaxed) - base_); }
  double allocations() const {
    return static_cast<double>(g_allocations.load(std::memory_order_relaxed) - allocations_);
  }

 private:
  std::int64_t base_;
  std::int64_t allocations_;
};

constexpr int kJointSets = 1024;  // pre-drawn joint vectors, cycled through (a power of two)

/// Random nonzero eta, entries of about 1e-3.
Eigen::VectorXd random_eta(const MinimalModel& model, Random& rng) {
  Eigen::VectorXd eta(model.parameter_count());
  for (Eigen::Index k = 0; k < eta.size(); ++k) eta[k] = rng.normal(1e-3);
  return eta;
}

void BM_ForwardKinematics_UR5(benchmark::State& state) {
  const Model ur5 = *builtin_robot("ur5");
  const MinimalModel model(ur5);
  Random rng(1);
  const Eigen::VectorXd eta = random_eta(model, rng);
  const Eigen::MatrixXd joints = random_joints(ur5, kJointSets, rng);
  Eigen::Index k = 0;
  const HeapWatch heap;
  for (auto _ : state) {
    SE3 f = model.forward_kinematics(joints.col(k), eta);
    benchmark::DoNotOptimize(f);
    k = (k + 1) & (kJointSets - 1);
  }
  state.SetItemsProcessed(state.iterations());
  if (kCountHeap) state.counters["allocs_per_pose"] = heap.allocations() / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ForwardKinematics_UR5);

void BM_NominalForwardKinematics_UR5(benchmark::State& state) {
  const Model ur5 = *builtin_robot("ur5");
  Random rng(1);
  const Eigen::MatrixXd joints = random_joints(ur5, kJointSets, rng);
  Eigen::Index k = 0;
  const HeapWatch heap;
  for (auto _ : state) {
    SE3 f = forward_kinematics(ur5, joints.col(k));
    benchmark::DoNotOptimize(f);
    k = (k + 1) & (kJointSets - 1);
  }
  state.SetItemsProcessed(state.iterations());
  if (kCountHeap) state.counters["allocs_per_pose"] = heap.allocations() / static_cast<double>(state.iterations());
}
BENCHMARK(BM_NominalForwardKinematics_UR5);

/// identification_jacobian over kJointSets configurations, with the heap watched.
void jacobian_bench(benchmark::State& state, const MinimalModel& model, const Eigen::VectorXd& eta,
                    const Eigen::MatrixXd& joints) {
  PoseJacobian J(6, model.parameter_count());
  Eigen::Index k = 0;
  const HeapWatch heap;
  for (auto _ : state) {
    SE3 f = model.identification_jacobian(joints.col(k), eta, J);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
    k = (k + 1) & (kJointSets - 1);
  }
  state.SetItemsProcessed(state.iterations());
  if (kCountHeap) state.counters["allocs_per_pose"] = heap.allocations() / static_cast<double>(state.iterations());
}

void BM_IdentificationJacobian_UR5(benchmark::State& state) {
  const Model ur5 = *builtin_robot("ur5");
  const MinimalModel model(ur5);
  Random rng(1);
  const Eigen::VectorXd eta = random_eta(model, rng);
  jacobian_bench(state, model, eta, random_joints(ur5, kJointSets, rng));
}
BENCHMARK(BM_IdentificationJacobian_UR5);

/// The elastic model (docs/compliance.md): a rigid pass for the loads, the
/// deflected pass, and the loads' change with each geometric parameter.
void BM_ElasticIdentificationJacobian_UR5(benchmark::State& state) {
  const Model ur5 = *builtin_robot("ur5");
  const MinimalModel model(ur5, ComplianceSpec{{1, 2, 3, 4}, Loading{}});
  Random rng(1);
  Eigen::VectorXd eta = random_eta(model, rng);
  eta.tail(4).setConstant(5e-4);
  jacobian_bench(state, model, eta, random_joints(ur5, kJointSets, rng));
}
BENCHMARK(BM_ElasticIdentificationJacobian_UR5);

// ---------------------------------------------------------------------------
// Identification on simulated data: gauss 0.5 mm / 5 mrad as in the paper's
// Calibration II (smr3 data takes the position part per SMR coordinate).

const NoiseModel kGauss{NoiseModel::Type::gauss, 5e-4, 5e-3};
constexpr std::uint64_t kActualSeed = 2;
constexpr std::uint64_t kDataSeed = 1;

/// Simulated measurements of a perturbed robot, made once per (robot, kind, poses).
const MeasurementSet& simulated(const std::string& robot, MeasurementKind kind, int poses) {
  static std::map<std::tuple<std::string, MeasurementKind, int>, std::unique_ptr<MeasurementSet>> cache;
  auto& slot = cache[{robot, kind, poses}];
  if (!slot) {
    const Model nominal = *builtin_robot(robot);
    const Model actual = perturbed_robot(nominal, kActualSeed);
    Random rng(kDataSeed);
    const Eigen::MatrixXd joints = random_joints(nominal, poses, rng);
    slot = std::make_unique<MeasurementSet>(simulate_measurements(actual, joints, kind, kGauss, rng,
                                                                  robot + "-" + std::to_string(poses)));
  }
  return *slot;
}

/// Peak resident set size (VmHWM) and current resident set size (VmRSS) of
/// this process in bytes, from /proc/self/status; 0 where unavailable.
std::pair<double, double> resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  double hwm = 0, rss = 0;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) hwm = 1024.0 * std::stod(line.substr(6));
    if (line.rfind("VmRSS:", 0) == 0) rss = 1024.0 * std::stod(line.substr(6));
  }
  return {hwm, rss};
}

/// Resets VmHWM to the current RSS (Linux, /proc/self/clear_refs "5").
bool reset_peak_resident() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.close();
  return static_cast<bool>(clear);
}

void run_identify(benchmark::State& state, const std::string& robot, MeasurementKind kind, Method method) {
  const auto poses = static_cast<int>(state.range(0));
  const MeasurementSet& data = simulated(robot, kind, poses);
  const MinimalModel model(*builtin_robot(robot));
  IdentificationOptions options;
  options.method = method;

  const bool rss_reset = reset_peak_resident();
  const double rss_before = resident_bytes().second;
  const HeapWatch heap;
  int iterations = 0;
  for (auto _ : state) {
    IdentificationResult r = identify(model, data, options);
    iterations = static_cast<int>(r.iterations.size()) - 1;
    benchmark::DoNotOptimize(r);
  }
  const double runs = static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations() * poses);  // poses/s
  state.counters["gn_iters"] = iterations;              // updates of eta per identify
  if (kCountHeap) {
    state.counters["allocs"] = heap.allocations() / runs;  // per identify
    // The most heap identify holds at once (its result included), over the data it reads.
    state.counters["peak_heap_B"] = heap.peak_bytes();
    state.counters["heap_B_per_pose"] = heap.peak_bytes() / poses;
  }
  if (rss_reset) state.counters["peak_rss_delta_B"] = resident_bytes().first - rss_before;
}

void BM_CalibrateML_KR500(benchmark::State& state) { run_identify(state, "kr500", MeasurementKind::pose, Method::ml); }
BENCHMARK(BM_CalibrateML_KR500)->Arg(50)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_CalibrateMIM_KR500(benchmark::State& state) {
  run_identify(state, "kr500", MeasurementKind::pose, Method::mim);
}
BENCHMARK(BM_CalibrateMIM_KR500)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_CalibrateTIM_KR500(benchmark::State& state) {
  run_identify(state, "kr500", MeasurementKind::pose, Method::tim);
}
BENCHMARK(BM_CalibrateTIM_KR500)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_CalibrateML_KR500_SMR3(benchmark::State& state) {
  run_identify(state, "kr500", MeasurementKind::smr3, Method::ml);
}
BENCHMARK(BM_CalibrateML_KR500_SMR3)->Arg(1000)->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------
// The whole calibrate flow as `poecal calibrate` runs it, in process: read the
// CSV, load the robot, calibrate, and render result.json and calibrated.json
// (into strings; the app's file writes are left out).

void BM_CalibrateProcess_1000(benchmark::State& state) {
  constexpr int kPoses = 1000;
  const std::filesystem::path csv = std::filesystem::temp_directory_path() /
                                    ("poecal_bench_" + std::to_string(::getpid()) + "_kr500_1000.csv");
  {
    std::ofstream out(csv, std::ios::binary | std::ios::trunc);
    write_measurements(out, simulated("kr500", MeasurementKind::pose, kPoses));
    if (!out) {
      state.SkipWithError("cannot write the temporary measurement file");
      return;
    }
  }
  const IdentificationOptions options;  // what `poecal calibrate` uses without options
  std::size_t bytes = 0;
  for (auto _ : state) {
    const MeasurementSet calibration = read_measurements(csv.string());
    const Model nominal = load_robot("kr500");
    const CalibrationResult result = calibrate(nominal, calibration, nullptr, options);
    std::string result_json = pipeline::result_json(result);
    std::string model_json = model_to_json(result.calibrated);
    benchmark::DoNotOptimize(result_json.data());
    benchmark::DoNotOptimize(model_json.data());
    bytes = result_json.size() + model_json.size();
  }
  std::error_code ignored;
  std::filesystem::remove(csv, ignored);
  state.SetItemsProcessed(state.iterations() * kPoses);
  state.counters["json_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_CalibrateProcess_1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
