//! When the run has shown the answer to each lesson's question: the
//! evidence [`TaskProgress`] keeps, read per lesson.

use super::TaskProgress;

impl TaskProgress {
    /// Whether the run has shown the answer to lesson `index`'s question:
    /// 1, the passive walker's foot lifted off on a slope steeper than the
    /// reference; 2, it came back to the cycle after a push; 3, θ's error
    /// grew in a stride and shrank over the walk; 4, a start from a yellow
    /// cell reached the cycle; 5, the passive walker ran down on flat
    /// ground; 6, the field's work passed max ψ − min ψ; 7, three learning
    /// iterations were done.
    pub fn revealed(&self, index: usize) -> bool {
        match index {
            0 => self.lifted_off_on.is_some(),
            1 => self.recovered,
            2 => self.error_grew_and_shrank,
            3 => self.yellow_converged,
            4 => self.ran_down_flat,
            5 => {
                let log = &self.work_log;
                log.budget().is_some_and(|b| log.total() > b)
            }
            _ => self.iterations >= 3,
        }
    }
}
