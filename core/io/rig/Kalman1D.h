#pragma once
// The scalar Kalman filter of seed 003, equations (3)-(6), with A = H = 1:
//   predict(pot):  theta_p = pot                      (3)
//                  P_p = A P A^T + Q                  (4)
//   correct(imu):  K = P_p H / (H P_p H + R), Y = imu - H theta_p
//                  theta = theta_p + K Y              (5)
//                  P = (1 - K H) P_p                  (6)
// The prediction replaces the state with the potentiometer reading, as the seed writes it, so only
// the variance carries over between steps. Variances are in the square of the estimate's unit
// (rad^2 for the platform angle). A plain value; not thread-safe for writing.
namespace scantag::io::rig {

class Kalman1D {
public:
    // q: prediction noise variance Q; r: measurement variance R; p0: variance before the first step.
    // Negative or non-finite inputs are a bug (std::invalid_argument).
    Kalman1D(double q, double r, double p0 = 0.0);

    void predict(double prediction);
    void correct(double measurement);
    // predict then correct; returns the new estimate.
    double step(double prediction, double measurement) {
        predict(prediction);
        correct(measurement);
        return estimate_;
    }

    double estimate() const { return estimate_; }
    double variance() const { return variance_; }
    double gain() const { return gain_; } // K of the last correct(), 0 before any

private:
    double q_, r_;
    double estimate_ = 0, variance_, gain_ = 0;
};

} // namespace scantag::io::rig
