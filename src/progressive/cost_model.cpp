// The cost model and the refinement scheduler (include/volfuse/progressive.hpp).
#include <cassert>
#include <cmath>

#include <volfuse/progressive.hpp>

namespace volfuse {
namespace {

// Weight of a new measurement in a rung's average: frames vary by tens of percent on a
// shared machine, and the view changes what a rung costs.
constexpr double kNewWeight = 0.5;

} // namespace

CostModel::CostModel(std::vector<Rung> ladder, int width, int height)
    : ladder_(std::move(ladder)), width_(width), height_(height), ms_(ladder_.size(), 0.0) {}

double CostModel::work(std::size_t rung) const {
    const Rung& r = ladder_[rung];
    const double w = std::ceil(double(width_) / r.image_divisor);
    const double h = std::ceil(double(height_) / r.image_divisor);
    return w * h / r.step_scale;
}

void CostModel::measured(std::size_t rung, double ms) {
    assert(rung < ms_.size());
    ms_[rung] = ms_[rung] > 0.0 ? (1.0 - kNewWeight) * ms_[rung] + kNewWeight * ms : ms;
}

double CostModel::predicted(std::size_t rung) const {
    if (ms_[rung] > 0.0)
        return ms_[rung];
    // A line t = a + b work through the measured rungs (least squares): a is what every
    // frame costs (set-up, read-back, magnification), b the cost of a unit of work.
    double n = 0.0, sw = 0.0, st = 0.0, sww = 0.0, swt = 0.0;
    for (std::size_t r = 0; r < ms_.size(); ++r)
        if (ms_[r] > 0.0) {
            const double w = work(r);
            n += 1.0;
            sw += w;
            st += ms_[r];
            sww += w * w;
            swt += w * ms_[r];
        }
    if (n == 0.0)
        return 0.0; // nothing measured: every rung looks free until one is drawn
    const double spread = n * sww - sw * sw;
    double b = spread > 0.0 ? (n * swt - sw * st) / spread : 0.0;
    double a = (st - b * sw) / n;
    if (b <= 0.0 || a < 0.0) { // too few or too noisy points: proportional to their mean
        b = st / sw;
        a = 0.0;
    }
    return a + b * work(rung);
}

std::size_t CostModel::first_within(double budget_ms) const {
    std::size_t best = 0;
    for (std::size_t r = 0; r < ms_.size(); ++r)
        if (predicted(r) <= budget_ms)
            best = r;
        else
            break;
    return best;
}

RefinementScheduler::RefinementScheduler(std::size_t rungs, double budget_ms)
    : rungs_(rungs), budget_ms_(budget_ms) {
    assert(rungs > 0);
}

void RefinementScheduler::view_changed(const CostModel& costs) {
    next_ = costs.first_within(budget_ms_);
}

void RefinementScheduler::drawn(std::size_t rung) {
    if (rung + 1 < rungs_)
        next_ = rung + 1;
    else
        next_.reset();
}

} // namespace volfuse
