//! pix2pix's Adam (β₁ 0.5, β₂ 0.999, ε 1e-8; no weight decay, no AMSGrad) with its per-parameter update fused
//! into one parallel pass on CPU devices.
//!
//! burn's `Adam` runs a dozen element-wise tensor operations per parameter, each a separate single-threaded
//! pass with its own allocation on the Flex backend; here each parameter's values, gradient and both moments
//! are read once and updated in place on rayon's threads. The arithmetic is burn's, operation for operation in
//! f32 (no fused multiply-adds), so the weights are bit-identical to burn's `Adam` and its saved state
//! (`AdamState`) is the same record. Other devices (GPUs) run burn's `Adam` itself.

use burn::optim::{Adam, AdamConfig, AdamState, AdaptiveMomentumState, ModuleOptimizer, Optimizer};
use burn::tensor::{Device, Tensor, TensorData};
use rayon::prelude::*;

const BETA_1: f32 = 0.5;
const BETA_2: f32 = 0.999;
const EPSILON: f32 = 1e-8;
/// Values per parallel task: small parameters (biases, norms) stay on one thread.
const TASK: usize = 1 << 14;

/// The optimiser of both networks and of the baselines.
pub(crate) fn adam() -> ModuleOptimizer {
    ModuleOptimizer::from(FusedAdam {
        burn: AdamConfig::new()
            .with_beta_1(BETA_1)
            .with_beta_2(BETA_2)
            .with_epsilon(EPSILON)
            .build(),
    })
}

#[derive(Clone)]
struct FusedAdam {
    /// The same optimiser for devices other than the CPU.
    burn: Adam,
}

impl Optimizer for FusedAdam {
    type State<const D: usize> = AdamState<D>;

    fn step<const D: usize>(
        &self,
        lr: f64,
        tensor: Tensor<D>,
        grad: Tensor<D>,
        state: Option<AdamState<D>>,
    ) -> (Tensor<D>, Option<AdamState<D>>) {
        let device = tensor.device();
        if !on_cpu(&device) {
            return self.burn.step(lr, tensor, grad, state);
        }
        let shape = tensor.shape();
        let values = |t: Tensor<D>| -> Vec<f32> {
            t.into_data().try_into_vec::<f32>().expect("f32 parameters")
        };
        let (mut p, g) = (values(tensor), values(grad));
        let (time, mut m, mut v) = match state {
            Some(s) => (
                s.momentum.time + 1,
                values(s.momentum.moment_1),
                values(s.momentum.moment_2),
            ),
            None => (1, vec![0.0; p.len()], vec![0.0; p.len()]),
        };
        // burn's scalars, computed as it does.
        let (f1, f2) = (1.0 - BETA_1, 1.0 - BETA_2);
        let bias_correction2_sqrt = (1.0 - BETA_2.powi(time as i32)).sqrt();
        let combined = bias_correction2_sqrt / (1.0 - BETA_1.powi(time as i32));
        let eps = EPSILON * bias_correction2_sqrt;
        let lr = lr as f32;
        let first = time == 1;
        p.par_chunks_mut(TASK)
            .zip(m.par_chunks_mut(TASK))
            .zip(v.par_chunks_mut(TASK))
            .zip(g.par_chunks(TASK))
            .for_each(|(((p, m), v), g)| {
                for (((p, m), v), &g) in p.iter_mut().zip(m).zip(v).zip(g) {
                    // The first step starts the moments at g·(1 − β) exactly as burn does (no 0·β term).
                    (*m, *v) = if first {
                        (g * f1, (g * g) * f2)
                    } else {
                        (*m * BETA_1 + g * f1, *v * BETA_2 + (g * g) * f2)
                    };
                    *p -= (*m * combined) / (v.sqrt() + eps) * lr;
                }
            });
        let tensor = |x: Vec<f32>| Tensor::from_data(TensorData::new(x, shape.clone()), &device);
        let momentum = AdaptiveMomentumState {
            time,
            moment_1: tensor(m),
            moment_2: tensor(v),
            max_moment_2: None,
        };
        (tensor(p), Some(AdamState::new(momentum)))
    }

    fn to_device<const D: usize>(state: AdamState<D>, device: &Device) -> AdamState<D> {
        <Adam as Optimizer>::to_device(state, device)
    }
}

/// Whether `device` is a CPU backend, where tensors' values are plain memory.
fn on_cpu(device: &Device) -> bool {
    #[cfg(feature = "ndarray")]
    #[allow(deprecated)]
    if *device == Device::ndarray() {
        return true;
    }
    *device == Device::flex()
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::module::{Module, Param};
    use burn::optim::GradientsParams;

    #[derive(Module, Debug)]
    struct Weights {
        w: Param<Tensor<2>>,
    }

    /// Three steps of the fused optimiser and of burn's `Adam` from the same weights and gradients give the same
    /// bits, including a parameter larger than one parallel task.
    #[test]
    fn fused_steps_equal_burns_adam_bit_for_bit() {
        let device = Device::flex().autodiff();
        let n = 3 * TASK / 2;
        let start: Vec<f32> = (0..n)
            .map(|i| ((i * 7919) % 1000) as f32 / 500.0 - 1.0)
            .collect();
        let weights = || Weights {
            w: Param::from_tensor(Tensor::from_data(
                TensorData::new(start.clone(), [2, n / 2]),
                &device,
            )),
        };
        let (mut ours, mut theirs) = (weights(), weights());
        let burns = || {
            AdamConfig::new()
                .with_beta_1(BETA_1)
                .with_beta_2(BETA_2)
                .with_epsilon(EPSILON)
                .init()
        };
        let (mut opt_ours, mut opt_theirs) = (adam(), burns());
        for step in 0..3 {
            // A loss whose gradient varies in sign and size over the weights and over the steps.
            let loss = |m: &Weights| {
                let w = m.w.val();
                (w.clone() * w.clone() * (step as f32 + 1.0) + w.sin()).sum()
            };
            let grads = GradientsParams::from_grads(loss(&ours).backward(), &ours);
            ours = opt_ours.step(2e-4 * (step + 1) as f64, ours, grads);
            let grads = GradientsParams::from_grads(loss(&theirs).backward(), &theirs);
            theirs = opt_theirs.step(2e-4 * (step + 1) as f64, theirs, grads);
            let bits = |m: &Weights| -> Vec<u32> {
                m.w.val()
                    .into_data()
                    .try_into_vec::<f32>()
                    .unwrap()
                    .iter()
                    .map(|x| x.to_bits())
                    .collect()
            };
            let (a, b) = (bits(&ours), bits(&theirs));
            assert_eq!(a.len(), n);
            let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
            assert_eq!(differ, 0, "step {step}: {differ} of {n} weights differ");
            assert_ne!(
                bits(&ours),
                start.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );
        }
    }
}
