//! Hot kernels compiled for the processor's widest vector instructions, chosen when they run.
//!
//! The build targets baseline x86-64 (SSE2: two f64 a vector), so that one binary runs on every
//! machine. A kernel run through [`widest`] is compiled a second time with the x86-64-v3
//! features (AVX2: four f64 a vector), and that copy runs where the processor has them
//! (detected by the standard library once, then a cached test). The results do not depend on
//! which copy runs: Rust never fuses a multiplication and an addition into an FMA, nor reorders
//! floating-point operations, on its own, so the wider copy performs the same IEEE operations on
//! the same operands in the same order, only more of them at once. (`reproduce`'s 29 CSVs and
//! 24 figures from a build for AVX2 throughout are byte for byte the baseline build's.)
//!
//! Only code inlined into the kernel is compiled for the wider instructions: the kernels'
//! [`Kernel::run`] and what they call are `#[inline(always)]`; a call out of them runs the
//! baseline code.

/// A kernel for [`widest`]: its `run` must be `#[inline(always)]` (as everything it calls), so
/// that it is compiled into each instruction set's copy.
pub(crate) trait Kernel {
    /// What the kernel returns.
    type Output;
    /// The kernel's work.
    fn run(self) -> Self::Output;
}

/// Adapts a [`Kernel`] to pulp's dispatch.
struct Dispatch<K>(K);

impl<K: Kernel> pulp::WithSimd for Dispatch<K> {
    type Output = K::Output;
    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> K::Output {
        self.0.run()
    }
}

/// `kernel.run()`, compiled for AVX2 where the processor has it (else the baseline copy).
#[inline(always)]
pub(crate) fn widest<K: Kernel>(kernel: K) -> K::Output {
    Widest::detect().run(kernel)
}

/// The instruction set [`widest`] chooses, detected once and kept (for a kernel run millions
/// of times, such as the transient right-hand side, where even the cached test adds up).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Widest(pulp::Arch);

impl Widest {
    /// The widest instruction set of this processor.
    pub fn detect() -> Self {
        Widest(pulp::Arch::new())
    }

    /// `kernel.run()` in the copy for this instruction set.
    #[inline(always)]
    pub fn run<K: Kernel>(self, kernel: K) -> K::Output {
        self.0.dispatch(Dispatch(kernel))
    }
}
