//! The math of the generated code: sine and cosine together from one argument
//! reduction, and the multiply-add family the fused kernels are generic over. Every
//! generated file calls these as `math::…` (`use graspc_runtime::math;` at its top), so
//! the file itself carries no math and one tested copy serves every model.
//!
//! - Sine and cosine: fdlibm's kernels (error below 1 ulp, as in musl and the `libm`
//!   crate) after a Cody–Waite reduction, for |x| < 10⁵ rad; beyond (and for NaN, ±∞)
//!   std's by default, libm's with the `libm` feature or without `std` (as on a `no_std`
//!   target). [`sin_cos_n`] takes every sine and cosine a kernel needs in one call, its
//!   lanes run as vectors by the compiler.
//!   Its constants are public for graspc's just-in-time compiler, which emits the
//!   same operations inline.
//! - Multiply-add: [`mul_add`] is fused only where the build enables the instruction;
//!   [`Fused`] always is, for the kernel copy compiled with AVX2 + FMA that a generated
//!   `kernel` chooses at run time when [`fused_available`] says the CPU has both.

// fdlibm's constants are written with the digits its source gives (more than an f64
// holds, each rounding to the intended double); `!(x.abs() < 1e5)` is deliberate: it is
// true for NaN as well
#![allow(
    clippy::excessive_precision,
    clippy::approx_constant,
    clippy::neg_cmp_op_on_partial_ord
)]

/// Whether the CPU running this has AVX2 and FMA, so that a generated kernel may run its
/// copy compiled for them (std's detection, cached by std after the first call). Always
/// `false` without `std` or with the `libm` feature (the build that reproduces a
/// `no_std` target's arithmetic) and on targets other than x86-64 without
/// FMA enabled at compile time (their one copy is the portable one).
#[inline]
pub fn fused_available() -> bool {
    #[cfg(all(
        feature = "std",
        not(feature = "libm"),
        target_arch = "x86_64",
        not(target_feature = "fma")
    ))]
    {
        std::is_x86_feature_detected!("fma") && std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(all(
        feature = "std",
        not(feature = "libm"),
        target_arch = "x86_64",
        not(target_feature = "fma")
    )))]
    {
        false
    }
}

#[cfg(all(feature = "std", not(feature = "libm")))]
#[inline(never)]
fn far(x: f64) -> (f64, f64) {
    (x.sin(), x.cos())
}
#[cfg(any(not(feature = "std"), feature = "libm"))]
#[inline(never)]
fn far(x: f64) -> (f64, f64) {
    (libm::sin(x), libm::cos(x))
}
/// fdlibm's sine kernel: coefficient of x³.
pub const S1: f64 = -1.66666666666666324348e-01;
/// fdlibm's sine kernel: coefficient of x⁵.
pub const S2: f64 = 8.33333333332248946124e-03;
/// fdlibm's sine kernel: coefficient of x⁷.
pub const S3: f64 = -1.98412698298579493134e-04;
/// fdlibm's sine kernel: coefficient of x⁹.
pub const S4: f64 = 2.75573137070700676789e-06;
/// fdlibm's sine kernel: coefficient of x¹¹.
pub const S5: f64 = -2.50507602534068634195e-08;
/// fdlibm's sine kernel: coefficient of x¹³.
pub const S6: f64 = 1.58969099521155010221e-10;
/// fdlibm's cosine kernel: coefficient of x⁴.
pub const C1: f64 = 4.16666666666666019037e-02;
/// fdlibm's cosine kernel: coefficient of x⁶.
pub const C2: f64 = -1.38888888888741095749e-03;
/// fdlibm's cosine kernel: coefficient of x⁸.
pub const C3: f64 = 2.48015872894767294178e-05;
/// fdlibm's cosine kernel: coefficient of x¹⁰.
pub const C4: f64 = -2.75573143513906633035e-07;
/// fdlibm's cosine kernel: coefficient of x¹².
pub const C5: f64 = 2.08757232129817482790e-09;
/// fdlibm's cosine kernel: coefficient of x¹⁴.
pub const C6: f64 = -1.13596475577881948265e-11;
/// 1.5·2⁵²: x + TO_INT − TO_INT rounds x to an integer (the reduction's quadrant).
pub const TO_INT: f64 = 1.5 / f64::EPSILON;
/// 2/π.
pub const INV_PIO2: f64 = 6.36619772367581382433e-01;
/// π/2, first 33 bits.
pub const PIO2_1: f64 = 1.57079632673412561417e+00;
/// π/2 − PIO2_1, first 33 bits.
pub const PIO2_2: f64 = 6.07710050630396597660e-11;
/// π/2 − PIO2_1 − PIO2_2, first 33 bits.
pub const PIO2_3: f64 = 2.02226624871116645580e-21;
/// π/2 − PIO2_1 − PIO2_2 − PIO2_3.
pub const PIO2_3T: f64 = 8.47842766036889956997e-32;
/// sin(x + y) on |x + y| ≤ π/4, y the tail of x.
#[inline(always)]
fn k_sin(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}
/// cos(x + y) on |x + y| ≤ π/4, y the tail of x.
#[inline(always)]
fn k_cos(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}
/// (sin x, cos x) of every lane, lane by lane the same IEEE operations (so a
/// lane's result does not depend on the number of lanes or on the other lanes,
/// and the compiler may run the lanes as one vector): x = n π/2 + (y0 + y1) by
/// Cody–Waite with π/2 in three parts (up to 118 bits of π/2, musl's "medium"
/// reduction with every step taken), then the kernels on |y0 + y1| ≤ π/4 and
/// the quadrant n mod 4 chosen by bit operations, without branches.
#[inline(always)]
fn lanes<const L: usize>(x: [f64; L]) -> ([f64; L], [f64; L]) {
    let mut s = [0.0; L];
    let mut c = [0.0; L];
    for k in 0..L {
        let x = x[k];
        let big = x * INV_PIO2 + TO_INT;
        let f_n = big - TO_INT;
        let n = big.to_bits();
        let t = x - f_n * PIO2_1;
        let w = f_n * PIO2_2;
        let r2 = t - w;
        let c2 = (t - r2) - w;
        let w = f_n * PIO2_3;
        let r = r2 - w;
        let c3 = (r2 - r) - w;
        let w = f_n * PIO2_3T - (c3 + c2);
        let y0 = r - w;
        let y1 = (r - y0) - w;
        let (sk, ck) = (k_sin(y0, y1), k_cos(y0, y1));
        let swap = 0u64.wrapping_sub(n & 1);
        let (sb, cb) = (sk.to_bits(), ck.to_bits());
        let so = (sb & !swap) | (cb & swap);
        let co = (cb & !swap) | (sb & swap);
        s[k] = f64::from_bits(so ^ ((n & 2) << 62));
        c[k] = f64::from_bits(co ^ ((n.wrapping_add(1) & 2) << 62));
    }
    (s, c)
}
/// (sin, cos) of every argument, four lanes at a time ([`lanes`]); arguments
/// with |x| ≥ 10⁵ (and NaN, ±∞) by [`far`].
#[inline(always)]
pub fn sin_cos_n<const N: usize>(x: [f64; N]) -> ([f64; N], [f64; N]) {
    let mut s = [0.0; N];
    let mut c = [0.0; N];
    // four lanes at a time, element by element: no copy of a length known only at run
    // time (such a copy, the last vector's, was a `memcpy` and a `memset` call per
    // vector where the loop was not unrolled)
    let mut k = 0;
    while k < N {
        let v: [f64; 4] = core::array::from_fn(|i| if k + i < N { x[k + i] } else { 0.0 });
        let (sv, cv) = lanes(v);
        for i in 0..4 {
            if k + i < N {
                s[k + i] = sv[i];
                c[k + i] = cv[i];
            }
        }
        k += 4;
    }
    if !x.iter().all(|v| v.abs() < 1.0e5) {
        for k in 0..N {
            if !(x[k].abs() < 1.0e5) {
                (s[k], c[k]) = far(x[k]);
            }
        }
    }
    (s, c)
}
/// (sin x, cos x): one lane of [`sin_cos_n`], bit for bit.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if !(x.abs() < 1.0e5) {
        return far(x);
    }
    let (s, c) = lanes([x]);
    (s[0], c[0])
}
/// a·b + c: one fused multiply-add (a single rounding) where the build enables
/// the instruction (std builds for x86-64 with `fma`, e.g. `-C
/// target-cpu=native`), else the product rounded, then the sum, exactly as
/// `a * b + c` (a software `fma` would cost far more than it saves).
#[inline(always)]
pub fn mul_add(a: f64, b: f64, c: f64) -> f64 {
    #[cfg(all(
        feature = "std",
        not(feature = "libm"),
        target_arch = "x86_64",
        target_feature = "fma"
    ))]
    {
        a.mul_add(b, c)
    }
    #[cfg(not(all(
        feature = "std",
        not(feature = "libm"),
        target_arch = "x86_64",
        target_feature = "fma"
    )))]
    {
        a * b + c
    }
}
/// A multiply-add a·b + c, chosen per compiled copy of the kernel.
pub trait MulAdd {
    /// a·b + c.
    fn mul_add(a: f64, b: f64, c: f64) -> f64;
    /// a + b·c.
    #[inline(always)]
    fn add_mul(a: f64, b: f64, c: f64) -> f64 {
        Self::mul_add(b, c, a)
    }
    /// a·b − c.
    #[inline(always)]
    fn mul_sub(a: f64, b: f64, c: f64) -> f64 {
        Self::mul_add(a, b, -c)
    }
    /// a − b·c.
    #[inline(always)]
    fn sub_mul(a: f64, b: f64, c: f64) -> f64 {
        Self::mul_add(-b, c, a)
    }
}
/// [`mul_add`]: fused only where the build enables FMA.
pub struct Plain;
impl MulAdd for Plain {
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        mul_add(a, b, c)
    }
}
/// Always one fused multiply-add: only for code compiled with the `fma` target
/// feature (elsewhere `f64::mul_add` is a slow software routine).
#[cfg(all(target_arch = "x86_64", not(target_feature = "fma")))]
pub struct Fused;
#[cfg(all(target_arch = "x86_64", not(target_feature = "fma")))]
impl MulAdd for Fused {
    #[inline(always)]
    fn mul_add(a: f64, b: f64, c: f64) -> f64 {
        #[cfg(feature = "std")]
        {
            a.mul_add(b, c)
        }
        // without std only a software fma exists; `fused_available` is false there, so
        // the generated code never chooses this copy
        #[cfg(not(feature = "std"))]
        {
            libm::fma(a, b, c)
        }
    }
}
/// a + b·c (as `mul_add`).
#[inline(always)]
pub fn add_mul(a: f64, b: f64, c: f64) -> f64 {
    mul_add(b, c, a)
}
/// a·b − c (as `mul_add`).
#[inline(always)]
pub fn mul_sub(a: f64, b: f64, c: f64) -> f64 {
    mul_add(a, b, -c)
}
/// a − b·c (as `mul_add`).
#[inline(always)]
pub fn sub_mul(a: f64, b: f64, c: f64) -> f64 {
    mul_add(-b, c, a)
}
/// sin x.
#[inline(always)]
pub fn sin(x: f64) -> f64 {
    sin_cos(x).0
}
/// cos x.
#[inline(always)]
pub fn cos(x: f64) -> f64 {
    sin_cos(x).1
}

#[cfg(all(test, feature = "std", not(feature = "libm")))]
mod tests {
    use super::*;

    /// A small deterministic generator (SplitMix64).
    struct SplitMix(u64);
    impl SplitMix {
        /// Uniform in [0, 1).
        fn unit(&mut self) -> f64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Units in the last place of the larger of |a|, |b| (at least the smallest normal's).
    fn ulp(a: f64, b: f64) -> f64 {
        let m = a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
        f64::from_bits(m.to_bits() + 1) - m
    }

    /// [`sin_cos`] against `std`'s: both claim an error below
    /// 1 ulp (fdlibm's kernels after an argument reduction to 118 bits or more of π/2;
    /// glibc's), so they differ by less than 2 ulp of the larger result, at any argument
    /// below 10⁵ rad, the multiples of π/2 where the reduction cancels most included.
    /// Beyond 10⁵ rad (and for NaN, ±∞) [`sin_cos`] calls `std`, so it equals it bit for bit.
    /// The batched `sin_cos_n`, whose lanes run as vectors, equals one-lane `sin_cos` bit for
    /// bit in every lane, whatever the batch size.
    #[test]
    fn sine_and_cosine_within_two_ulp_of_std() {
        let mut rng = SplitMix(41);
        let mut xs: Vec<f64> = Vec::new();
        for _ in 0..20_000 {
            // magnitudes 1e-8 .. 1e5, both signs
            let m = 10f64.powf(-8.0 + 13.0 * rng.unit());
            xs.push(if rng.unit() < 0.5 { -m } else { m });
        }
        for k in (-2000i32..=2000).filter(|&k| k != 0) {
            let x = f64::from(k) * std::f64::consts::FRAC_PI_2;
            for d in -3i64..=3 {
                let b = x.to_bits() as i64 + d;
                xs.push(f64::from_bits(b as u64));
            }
        }
        let pi4 = std::f64::consts::FRAC_PI_4;
        xs.extend([0.0, -0.0, 1e-300, -5e-324, pi4, -pi4, 99_999.9]);
        let mut worst = 0.0_f64;
        for &x in &xs {
            let (s, c) = sin_cos(x);
            let (es, ec) = (x.sin(), x.cos());
            for (got, want, what) in [(s, es, "sin"), (c, ec, "cos")] {
                let err = (got - want).abs() / ulp(got, want);
                worst = worst.max(err);
                assert!(
                    err < 2.0,
                    "{what}({x:e}) = {got:e}, std {want:e}: {err} ulp"
                );
            }
        }
        eprintln!(
            "largest difference from std: {worst} ulp over {} arguments",
            xs.len()
        );
        for x in [
            1e5,
            -1e5,
            3.7e7,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            let (s, c) = sin_cos(x);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (x.sin().to_bits(), x.cos().to_bits()),
                "{x:e}"
            );
        }
        // batches of 1 to 9 arguments (whole vectors and a partial last one), far
        // arguments mixed in
        fn batch<const N: usize>(xs: &[f64], at: &mut usize) {
            let v: [f64; N] = core::array::from_fn(|k| {
                *at += 7919;
                if k == 2 { 2.5e6 } else { xs[*at % xs.len()] }
            });
            let (s, c) = sin_cos_n(v);
            for k in 0..N {
                let (s1, c1) = sin_cos(v[k]);
                assert_eq!(
                    (s[k].to_bits(), c[k].to_bits()),
                    (s1.to_bits(), c1.to_bits()),
                    "N = {N}, lane {k}"
                );
            }
        }
        let mut at = 0;
        batch::<1>(&xs, &mut at);
        batch::<2>(&xs, &mut at);
        batch::<3>(&xs, &mut at);
        batch::<4>(&xs, &mut at);
        batch::<5>(&xs, &mut at);
        batch::<6>(&xs, &mut at);
        batch::<7>(&xs, &mut at);
        batch::<8>(&xs, &mut at);
        batch::<9>(&xs, &mut at);
        batch::<13>(&xs, &mut at);
    }

    /// The plain multiply-add is `a * b + c` where the build does not enable FMA, and
    /// `Fused` one rounding: a case where the two differ shows which is which.
    #[test]
    fn multiply_adds() {
        // (1 + 2⁻³⁰)² − 1 needs the product's low bits: one rounding keeps them
        let a = 1.0 + 2f64.powi(-30);
        let fused = 2f64.powi(-29) + 2f64.powi(-60);
        #[cfg(all(target_arch = "x86_64", not(target_feature = "fma")))]
        assert_eq!(<Fused as MulAdd>::mul_add(a, a, -1.0), fused);
        #[cfg(not(target_feature = "fma"))]
        assert_eq!(mul_add(a, a, -1.0), a * a - 1.0);
        assert_ne!(a * a - 1.0, fused);
        assert_eq!(<Plain as MulAdd>::sub_mul(1.0, 2.0, 3.0), -5.0);
        assert_eq!(add_mul(1.0, 2.0, 3.0), 7.0);
        assert_eq!(mul_sub(2.0, 3.0, 1.0), 5.0);
    }
}
