// Capillary liquid bridge of Willett et al. (Langmuir 16, 2000) as used by Roy, Singh, Luding,
// Weinhart, WCPT7 2014, eqs. 7-10.
//
// Header-only, no LIGGGHTS dependency: the LIGGGHTS model class and the unit tests call the
// same functions. Sign convention as LIGGGHTS' Fn: positive pushes the surfaces apart, so the
// capillary force is negative. s = -delta is the gap between the surfaces (< 0 in contact).
//
// What needs cbrt/cos is computed once per type pair (willettPairConstants); a bridge's constants
// follow from r_eff with two divisions and a square root (willettBridge); willettForce is the
// hot path: two multiply-adds and one division.
#ifndef WETGRAN_LAWS_WILLETT_H
#define WETGRAN_LAWS_WILLETT_H

#include <cmath>

namespace wetgran {
namespace laws {

// The constants of one bridge (of one pair of radii and types).
struct WillettBridge {
    double fmax;       // 2 pi gamma r_eff cos(theta)  [N], force at contact
    double invLength;  // sqrt(r_eff / V_b)           [1/m], s_hat = s * invLength
    double sCrit;      // rupture distance, eq. 8      [m]
};

// Effective radius: harmonic mean 2 r_i r_j / (r_i + r_j). A wall is the limit r_j -> inf: 2 r_i.
inline double willettEffectiveRadius(double ri, double rj)
{
    return 2.0 * ri * rj / (ri + rj);
}
inline double willettEffectiveRadiusWall(double ri)
{
    return 2.0 * ri;
}

// What a bridge's constants depend on besides r_eff, for one type pair: computed once per run,
// so that f_max, 1/length and s_crit can be derived from r_eff in the hot path with two divisions
// and a square root (no cos, no cbrt), in willettBridge's order of operations: the same bits.
struct WillettPairConstants {
    double twoPiGamma;   // 2 pi gamma
    double cosTheta;     // cos(theta)
    double vb;           // V_b
    double cbrtVb;       // V_b^(1/3)
    double thetaFactor;  // 1 + theta/2
};

inline WillettPairConstants willettPairConstants(double vb, double gamma, double theta)
{
    const WillettPairConstants k = {2.0 * M_PI * gamma, std::cos(theta), vb, std::cbrt(vb), 1.0 + 0.5 * theta};
    return k;
}

// f_max = 2 pi gamma r_eff cos(theta), eq. 7 at contact.
inline double willettFmax(double rEff, const WillettPairConstants &k)
{
    return k.twoPiGamma * rEff * k.cosTheta;
}

// 1/length = sqrt(r_eff / V_b): s_hat = s * 1/length.
inline double willettInvLength(double rEff, const WillettPairConstants &k)
{
    return std::sqrt(rEff / k.vb);
}

// Rupture distance, eq. 8: r_eff (1 + theta/2) [ (V/r^3)^(1/3) + 0.1 (V/r^3)^(2/3) ],
// theta in radians. Zero for V_b = 0.
inline double willettRuptureDistance(double rEff, const WillettPairConstants &k)
{
    const double x = k.cbrtVb / rEff;  // (V_b / r_eff^3)^(1/3)
    return rEff * k.thetaFactor * (x + 0.1 * x * x);
}

inline double willettRuptureDistance(double rEff, double vb, double theta)
{
    return willettRuptureDistance(rEff, willettPairConstants(vb, 0.0, theta));
}

// Constants of a bridge between surfaces with effective radius rEff, of a type pair with V_b > 0.
inline WillettBridge willettBridge(double rEff, const WillettPairConstants &k)
{
    WillettBridge b;
    b.fmax = willettFmax(rEff, k);
    b.invLength = willettInvLength(rEff, k);
    b.sCrit = willettRuptureDistance(rEff, k);
    return b;
}

// The same for liquid volume vb > 0, surface tension gamma and contact angle theta (radians).
inline WillettBridge willettBridge(double rEff, double vb, double gamma, double theta)
{
    return willettBridge(rEff, willettPairConstants(vb, gamma, theta));
}

// The two branches of the law as functions of the gap s, each continued beyond its ends, for
// the event correction (laws/event_correction.h): touching, and on the gap (eq. 7 without the
// cut-offs at contact and rupture).
struct WillettTouching {
    double fmax;
    double operator()(double) const { return -fmax; }
};
struct WillettOnGap {
    WillettBridge bridge;
    double operator()(double s) const
    {
        const double sh = s * bridge.invLength;
        return -bridge.fmax / (1.0 + sh * (1.05 + 2.5 * sh));
    }
};

// Eqs. 7 and 10: -fmax in contact (s <= 0), -fmax / (1 + 1.05 s_hat + 2.5 s_hat^2) on the gap
// 0 < s <= s_crit, zero beyond (the caller then ruptures the bridge).
inline double willettForce(const WillettBridge &b, double s)
{
    if (s <= 0.0) return -b.fmax;
    if (s > b.sCrit) return 0.0;
    const WillettOnGap onGap = {b};
    return onGap(s);
}

// Work to pull a bridge from contact to rupture, integral of |f| ds over 0..s_crit. With
// s_hat = s sqrt(r/V): fmax sqrt(V/r) * int_0^u dx / (1 + 1.05 x + 2.5 x^2), u = s_crit sqrt(r/V),
// whose discriminant 4*2.5 - 1.05^2 > 0 gives the arctan form.
inline double willettWork(const WillettBridge &b)
{
    const double rootD = std::sqrt(4.0 * 2.5 - 1.05 * 1.05);
    const double u = b.sCrit * b.invLength;
    const double integral =
        (2.0 / rootD) * (std::atan((2.0 * 2.5 * u + 1.05) / rootD) - std::atan(1.05 / rootD));
    return b.fmax * integral / b.invLength;
}

} // namespace laws
} // namespace wetgran

#endif
