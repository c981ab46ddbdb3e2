//! The FMI 2.0 Model Exchange functions of an [`Instance`], in safe Rust: the state machine
//! of section 3.2.3 (from [`crate::state`]), the size and finiteness checks, and the calls
//! into [`ModelExchange`]. Each face's C side turns the C calls into calls of these methods.

use super::{Face, Instance, Logger, Meta, Res, Status};
use crate::exchange::{EventUpdate, Exchange, ModelExchange};
use crate::logger::LogCtx;
use crate::state::{Func, State};
use crate::vars::Store;
use std::sync::Arc;

impl<M: ModelExchange> Instance<M> {
    /// `fmi2Instantiate` with `fmi2ModelExchange`: as [`Instance::new`], for Model Exchange.
    pub fn new_model_exchange(
        meta: Arc<Meta<M>>,
        face: &'static Face,
        name: &str,
        logger: Logger,
        parameter_file: Option<(&str, &str)>,
    ) -> Result<Self, (Logger, String)> {
        if meta.table.event_indicators.is_none() {
            return Err((logger, "this FMU does not offer Model Exchange".into()));
        }
        let mut i = Instance::new(meta, face, name, logger, parameter_file)?;
        i.set_exchange(Some(Exchange::of()));
        Ok(i)
    }

    /// Number of continuous states.
    pub fn state_count(&self) -> usize {
        self.nx
    }

    /// Number of event indicators.
    pub fn event_indicator_count(&self) -> usize {
        self.nz
    }

    /// The state table, and that the instance is one of Model Exchange.
    fn enter_me(&mut self, f: Func) -> Res {
        if self.exchange.is_none() {
            self.enter(f)?;
            let why = self.face.not_model_exchange;
            return self.fail(f, why);
        }
        self.enter(f)
    }

    /// Refuses an array of the wrong length: `what` names the C argument (`nx`, `ni`).
    fn check_len(&mut self, f: Func, what: &str, n: usize) -> Res {
        let (want, kind) = if what == "ni" {
            (self.nz, "event indicators")
        } else {
            (self.nx, "continuous states")
        };
        if n == want {
            Ok(())
        } else {
            self.fail(f, &format!("{what} = {n} but this FMU has {want} {kind}"))
        }
    }

    /// The name of continuous state `k` (for messages).
    fn continuous_state_name(&self, k: usize) -> String {
        self.meta
            .table
            .states()
            .get(k)
            .and_then(|&(s, _)| self.meta.var(Store::Real, s))
            .map(|v| v.name.clone())
            .unwrap_or_else(|| format!("#{k}"))
    }

    /// The name of the derivative of continuous state `k` (for messages).
    fn derivative_name(&self, k: usize) -> String {
        self.meta
            .table
            .states()
            .get(k)
            .and_then(|&(_, d)| self.meta.var(Store::Real, d))
            .map(|v| v.name.clone())
            .unwrap_or_else(|| format!("#{k}"))
    }

    /// Logs a refusal that an integrator may retry with a smaller step (`fmi2Discard`); the
    /// state does not change.
    fn discard(&mut self, f: Func, message: &str) -> Res<Status> {
        self.logger
            .discard(&format!("{}: {message}", self.fname(f)));
        Ok(Status::Discard)
    }

    /// In initialization mode, recompute from what was set (as a get does).
    fn prepare_init_get(&mut self, f: Func) -> Res {
        if self.state == State::InitializationMode && self.dirty {
            self.initialize(f)?;
        }
        Ok(())
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t: f64) -> Res {
        let f = Func::SetTime;
        self.enter_me(f)?;
        if !t.is_finite() {
            return self.fail(f, &format!("time = {t} is not a finite number"));
        }
        if t < self.start_time {
            return self.fail(
                f,
                &format!(
                    "time = {t} is before the startTime {} of {}",
                    self.start_time,
                    (self.face.func)(Func::SetupExperiment)
                ),
            );
        }
        self.time = t;
        self.last_successful_time = t;
        self.dirty = true;
        Ok(())
    }

    /// `fmi2SetContinuousStates`: all are checked before any is used.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Res<Status> {
        let f = Func::SetContinuousStates;
        self.enter_me(f)?;
        self.check_len(f, "nx", x.len())?;
        if let Some(k) = x.iter().position(|v| !v.is_finite()) {
            let name = self.continuous_state_name(k);
            return self
                .fail(
                    f,
                    &format!("x[{k}] ({name}) = {} is not a finite number", x[k]),
                )
                .map(|()| Status::Ok);
        }
        if let Err(e) = self.model.set_continuous_states(x) {
            return self.discard(f, &format!("states refused: {e}"));
        }
        self.dirty = true;
        Ok(Status::Ok)
    }

    /// `fmi2GetContinuousStates`.
    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Res {
        let f = Func::GetContinuousStates;
        self.enter_me(f)?;
        self.check_len(f, "nx", out.len())?;
        self.prepare_init_get(f)?;
        self.model.continuous_states(out);
        Ok(())
    }

    /// `fmi2GetNominalsOfContinuousStates`.
    pub fn get_nominals(&mut self, out: &mut [f64]) -> Res {
        let f = Func::GetNominalsOfContinuousStates;
        self.enter_me(f)?;
        self.check_len(f, "nx", out.len())?;
        self.model.nominals(&self.values, out);
        if let Some(k) = out.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            let name = self.continuous_state_name(k);
            return self.fail(f, &format!("nominal of {name} = {} is not > 0", out[k]));
        }
        Ok(())
    }

    /// `fmi2GetDerivatives`: a failed or non-finite evaluation is `fmi2Discard` (the master's
    /// integrator may retry with a smaller step) and changes nothing.
    pub fn get_derivatives(&mut self, out: &mut [f64]) -> Res<Status> {
        let f = Func::GetDerivatives;
        self.enter_me(f)?;
        self.check_len(f, "nx", out.len())?;
        if let Err(e) = self.model.derivatives(&self.values, self.time, out) {
            return self.discard(f, &format!("at time {}: {e}", self.time));
        }
        if let Some(k) = out.iter().position(|v| !v.is_finite()) {
            let name = self.derivative_name(k);
            let msg = format!("at time {}: {name} = {} is not finite", self.time, out[k]);
            return self.discard(f, &msg);
        }
        Ok(Status::Ok)
    }

    /// `fmi2GetEventIndicators`.
    pub fn get_event_indicators(&mut self, out: &mut [f64]) -> Res<Status> {
        let f = Func::GetEventIndicators;
        self.enter_me(f)?;
        self.check_len(f, "ni", out.len())?;
        self.prepare_init_get(f)?;
        if let Err(e) = self.model.event_indicators(&self.values, self.time, out) {
            return self.discard(f, &format!("at time {}: {e}", self.time));
        }
        if let Some(k) = out.iter().position(|v| !v.is_finite()) {
            let msg = format!(
                "at time {}: event indicator {k} = {} is not finite",
                self.time, out[k]
            );
            return self.discard(f, &msg);
        }
        Ok(Status::Ok)
    }

    /// `fmi2EnterEventMode`.
    pub fn enter_event_mode(&mut self) -> Res {
        self.enter_me(Func::EnterEventMode)?;
        self.state = State::EventMode;
        self.dirty = true;
        Ok(())
    }

    /// `fmi2NewDiscreteStates`: the model's event update at the current time; every output is
    /// written.
    pub fn new_discrete_states(&mut self) -> Res<EventUpdate> {
        let f = Func::NewDiscreteStates;
        self.enter_me(f)?;
        let mut values = self.values.clone();
        let r = {
            let mut ctx = LogCtx(&self.logger, self.time);
            self.model
                .update_discrete_states(&mut values, self.time, &mut ctx)
        };
        let info = match r {
            Ok(info) => info,
            Err(e) => {
                return self.fail(
                    f,
                    &format!("event update at time {} failed: {e}", self.time),
                )
            }
        };
        if let Some(msg) = self.non_finite_output(&values) {
            return self.fail(
                f,
                &format!("the event update at time {} gave {msg}", self.time),
            );
        }
        if let Some(t) = info.next_event_time {
            if !(t.is_finite() && t >= self.time) {
                let msg = format!(
                    "the model's next event time {t} is before the time {}",
                    self.time
                );
                return self.fail(f, &msg);
            }
        }
        self.values = values;
        self.dirty = false;
        Ok(info)
    }

    /// `fmi2EnterContinuousTimeMode`.
    pub fn enter_continuous_time_mode(&mut self) -> Res {
        self.enter_me(Func::EnterContinuousTimeMode)?;
        self.state = State::ContinuousTimeMode;
        Ok(())
    }

    /// `fmi2CompletedIntegratorStep`: returns `(enterEventMode, terminateSimulation)`.
    pub fn completed_integrator_step(&mut self, no_set_prior: bool) -> Res<(bool, bool)> {
        let f = Func::CompletedIntegratorStep;
        self.enter_me(f)?;
        self.no_set_prior = no_set_prior;
        let r = {
            let mut ctx = LogCtx(&self.logger, self.time);
            self.model
                .completed_integrator_step(&mut self.values, self.time, &mut ctx)
        };
        match r {
            Ok(event) => {
                self.dirty = true;
                Ok((event, false))
            }
            Err(e) => self.fail(f, &format!("at time {}: {e}", self.time)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Ctx, Model, ModelInfo, StateReader, StateWriter, StepError, Values};
    use crate::{Decl, Table, VecSink};

    /// `x' = -k x + u`, one event indicator `x - 0.5`; `u` a discrete Real input, `k` tunable.
    #[derive(Clone, Debug, Default)]
    struct Decay {
        x: f64,
    }

    const K: usize = 0;
    const U: usize = 1;
    const X: usize = 2;
    const DX: usize = 3;

    impl Model for Decay {
        const INFO: ModelInfo = ModelInfo {
            model_name: "Decay",
            model_identifier: "Decay",
            description: "decays",
            version: "1",
            author: "t",
            parameter_file: None,
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 0.1,
            tolerance: 1e-6,
        };
        type Vars = ();
        fn declare(t: &mut Table) {
            let _ = t.real(
                "k",
                Decl::tunable().start(1.0).range(0.0, 10.0).desc("rate"),
            );
            let _ = t.real(
                "u",
                Decl::input(0.0)
                    .variability(crate::Variability::Discrete)
                    .desc("discrete input"),
            );
            let x = t.real("x", Decl::output().desc("x"));
            let _ = t.real("der(x)", Decl::local().desc("dx/dt").derivative_of(x.vr()));
            t.model_exchange(1);
        }
        fn new(_: &(), _: &Values) -> Result<Self, String> {
            Ok(Decay::default())
        }
        fn initialize(&mut self, v: &mut Values, _: &mut dyn Ctx) -> Result<(), String> {
            self.x = 1.0;
            v.real[X] = 1.0;
            Ok(())
        }
        fn do_step(
            &mut self,
            _: &mut Values,
            _: f64,
            _: f64,
            _: &mut dyn Ctx,
        ) -> Result<(), StepError> {
            Err(StepError::Error("Model Exchange only".into()))
        }
        fn save(&self, w: &mut StateWriter) {
            w.f64(self.x);
        }
        fn load(&mut self, r: &mut StateReader<'_>) -> Result<(), String> {
            self.x = r.f64()?;
            Ok(())
        }
    }

    impl ModelExchange for Decay {
        fn continuous_states(&self, x: &mut [f64]) {
            x[0] = self.x;
        }
        fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), String> {
            self.x = x[0];
            Ok(())
        }
        fn derivatives(&mut self, v: &Values, _: f64, dx: &mut [f64]) -> Result<(), String> {
            dx[0] = -v.real[K] * self.x + v.real[U];
            Ok(())
        }
        fn event_indicators(&mut self, _: &Values, _: f64, z: &mut [f64]) -> Result<(), String> {
            z[0] = self.x - 0.5;
            Ok(())
        }
        fn exchange_outputs(&mut self, v: &mut Values, _: f64) -> Result<(), String> {
            v.real[X] = self.x;
            v.real[DX] = -v.real[K] * self.x + v.real[U];
            Ok(())
        }
        fn update_discrete_states(
            &mut self,
            v: &mut Values,
            t: f64,
            _: &mut dyn Ctx,
        ) -> Result<EventUpdate, String> {
            self.exchange_outputs(v, t)?;
            Ok(EventUpdate::default())
        }
    }

    fn ct() -> (Instance<Decay>, VecSink) {
        let sink = VecSink::default();
        let logger = Logger::new(Box::new(sink.clone()), true);
        let meta = Arc::new(Meta::<Decay>::build().unwrap());
        let mut i =
            Instance::new_model_exchange(meta, &crate::face::TEST, "d", logger, None).unwrap();
        i.setup_experiment(None, 0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.new_discrete_states().unwrap();
        i.enter_continuous_time_mode().unwrap();
        (i, sink)
    }

    fn last(s: &VecSink) -> String {
        s.0.lock()
            .unwrap()
            .last()
            .map(|m| m.2.clone())
            .unwrap_or_default()
    }

    #[test]
    fn continuous_time_mode_takes_only_continuous_inputs_and_no_parameters() {
        let (mut i, s) = ct();
        assert!(i.set_real(&[U as u32], &[1.0]).is_err());
        assert_eq!(
            last(&s),
            "fmi2SetReal: u is a discrete input: in state ContinuousTimeMode only continuous \
             inputs can be set (call fmi2EnterEventMode first)"
        );
        let (mut i, s) = ct();
        assert!(i.set_real(&[K as u32], &[2.0]).is_err());
        assert_eq!(
            last(&s),
            "fmi2SetReal: k cannot be set in state ContinuousTimeMode"
        );
        // At an event both may be set, and the derivatives follow.
        let (mut i, _) = ct();
        i.enter_event_mode().unwrap();
        i.set_real(&[U as u32, K as u32], &[1.0, 2.0]).unwrap();
        let mut dx = [0.0];
        assert_eq!(i.get_derivatives(&mut dx), Ok(Status::Ok));
        assert_eq!(dx[0], -2.0 * 1.0 + 1.0);
    }

    #[test]
    fn a_get_after_a_refused_call_or_terminate_gives_the_outputs_of_the_current_state() {
        type Refusal = fn(&mut Instance<Decay>) -> bool;
        let refusals: [(&str, Refusal); 5] = [
            ("SetTime(NaN)", |i| i.set_time(f64::NAN).is_err()),
            ("SetContinuousStates(NaN)", |i| {
                i.set_continuous_states(&[f64::NAN]).is_err()
            }),
            ("nx = 2", |i| i.set_continuous_states(&[0.0, 0.0]).is_err()),
            ("DoStep", |i| i.do_step(0.5, 0.1, false).is_err()),
            ("Terminate", |i| i.terminate().is_ok()),
        ];
        for (what, call) in refusals {
            let (mut i, _) = ct();
            i.set_time(0.5).unwrap();
            i.set_continuous_states(&[0.25]).unwrap();
            i.completed_integrator_step(true).unwrap();
            assert!(call(&mut i), "{what}");
            let mut out = [0.0; 2];
            assert_eq!(
                i.get_real(&[X as u32, DX as u32], &mut out),
                Ok(()),
                "{what}"
            );
            assert_eq!(out, [0.25, -0.25], "after {what}: the values of time 0");
        }
        // An error before initialization leaves the values as they are (no state to follow).
        let sink = VecSink::default();
        let logger = Logger::new(Box::new(sink.clone()), true);
        let meta = Arc::new(Meta::<Decay>::build().unwrap());
        let mut i =
            Instance::new_model_exchange(meta, &crate::face::TEST, "d", logger, None).unwrap();
        assert!(i.set_time(f64::NAN).is_err());
        let mut out = [9.0];
        assert_eq!(i.get_real(&[X as u32], &mut out), Ok(()));
        assert_eq!(out, [0.0]);
    }

    #[test]
    fn gets_follow_the_time_and_states_the_master_sets() {
        let (mut i, _) = ct();
        i.set_time(0.5).unwrap();
        i.set_continuous_states(&[0.25]).unwrap();
        let (mut out, mut z) = ([0.0; 2], [0.0]);
        i.get_real(&[X as u32, DX as u32], &mut out).unwrap();
        assert_eq!(out, [0.25, -0.25]);
        assert_eq!(i.get_event_indicators(&mut z), Ok(Status::Ok));
        assert_eq!(z[0], 0.25 - 0.5);
        assert_eq!(i.completed_integrator_step(true), Ok((false, false)));
        assert_eq!(i.time(), 0.5);
    }
}
