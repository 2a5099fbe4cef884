//! Parallel iteration over independent frequencies, speeds and cases: rayon's with the
//! `parallel` feature (on by default), plain sequential iterators without it. The results are
//! the same either way: every item is computed on its own and collected in order, and where
//! items can fail, the results are collected first and the first failed item's error (in
//! order) is returned, not whichever thread failed first. Only the adapters used today are
//! provided without the feature; a reduction (a parallel `sum` of floats) would not give the
//! same bits and is not to be used here.

#[cfg(feature = "parallel")]
pub(crate) use rayon::prelude::*;
#[cfg(feature = "parallel")]
pub(crate) use rayon::{current_num_threads, scope};

#[cfg(not(feature = "parallel"))]
pub(crate) use sequential::*;

#[cfg(not(feature = "parallel"))]
mod sequential {
    /// `into_par_iter()` as `into_iter()`.
    pub(crate) trait IntoParallelIterator: IntoIterator + Sized {
        fn into_par_iter(self) -> Self::IntoIter {
            self.into_iter()
        }
    }

    impl<I: IntoIterator> IntoParallelIterator for I {}

    /// `par_iter()` as `iter()`.
    pub(crate) trait ParallelSlice<T> {
        fn par_iter(&self) -> std::slice::Iter<'_, T>;
    }

    impl<T> ParallelSlice<T> for [T] {
        fn par_iter(&self) -> std::slice::Iter<'_, T> {
            self.iter()
        }
    }

    /// `par_chunks()` as `chunks()`.
    pub(crate) trait ParallelChunks<T> {
        fn par_chunks(&self, size: usize) -> std::slice::Chunks<'_, T>;
    }

    impl<T> ParallelChunks<T> for [T] {
        fn par_chunks(&self, size: usize) -> std::slice::Chunks<'_, T> {
            self.chunks(size)
        }
    }

    /// `par_bridge()` as the iterator itself.
    pub(crate) trait ParallelBridge: Iterator + Sized {
        fn par_bridge(self) -> Bridge<Self> {
            Bridge(self)
        }
    }

    impl<I: Iterator> ParallelBridge for I {}

    /// A bridged iterator, run in order on the calling thread.
    pub(crate) struct Bridge<I>(I);

    impl<I: Iterator> Bridge<I> {
        /// Calls `f` with `init` on each item in order.
        pub(crate) fn for_each_with<T>(self, mut init: T, f: impl Fn(&mut T, I::Item)) {
            for item in self.0 {
                f(&mut init, item);
            }
        }
    }

    /// One thread.
    pub(crate) fn current_num_threads() -> usize {
        1
    }

    /// Runs `f` on the calling thread.
    pub(crate) fn scope<R>(f: impl FnOnce(&()) -> R) -> R {
        f(&())
    }
}
