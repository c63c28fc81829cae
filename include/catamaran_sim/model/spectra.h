/// \file spectra.h
/// \brief The spectra behind the random environment. One-sided, per rad/s unless named _hz.
#pragma once

namespace catamaran_sim {
namespace model {

/// \brief NORSOK (Frøya) spectrum of the longitudinal wind speed fluctuation at height z
/// [(m/s)^2 / Hz] (NORSOK N-003 (2007) §6.3; DNV-RP-C205 (2010) eq. 2.23; Fossen 2011 §8.1.2):
///   S(f) = 320 (U0/10)^2 (z/10)^0.45 / (1 + x^n)^(5 / (3 n)),
///   x = 172 f (z/10)^(2/3) (U0/10)^(-0.75),  n = 0.468
/// with U0 the one-hour mean wind speed at 10 m [m/s], f [Hz], z [m].
double norsokWindSpectrumHz(double f_hz, double u10, double z);

/// \brief Modified Pierson-Moskowitz (ITTC, two-parameter Bretschneider) wave spectrum
/// [m^2 s/rad] (DNV-RP-C205 (2010) eq. 3.5.5.1; Fossen 2011 eq. 8.61):
///   S(w) = 5/16 Hs^2 wp^4 w^-5 exp(-5/4 (wp/w)^4),  wp = 2 pi / Tp.
/// Its integral over (0, inf) is Hs^2 / 16 exactly.
double piersonMoskowitz(double omega, double hs, double tp);

/// \brief JONSWAP wave spectrum [m^2 s/rad] (DNV-RP-C205 (2010) eq. 3.5.5.2):
///   S_J(w) = A_g S_PM(w) gamma^exp(-(w - wp)^2 / (2 sigma^2 wp^2)),  A_g = 1 - 0.287 ln(gamma),
///   sigma = 0.07 for w <= wp, 0.09 above.
double jonswap(double omega, double hs, double tp, double gamma);

/// \brief First-order Gauss-Markov process x' = -x / tau + w (Fossen 2011 §8.3 for the current
/// speed and direction) of stationary variance sigma^2: S(w) = (2 sigma^2 tau / pi) / (1 + (w tau)^2)
/// [unit^2 s/rad]; its integral over (0, inf) is sigma^2.
double gaussMarkovSpectrum(double omega, double sigma, double tau);

}  // namespace model
}  // namespace catamaran_sim
