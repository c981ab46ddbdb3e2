//! `documentation/index.html`: the variables table, the model's equations and a plot of a
//! default run, all derived from the model itself.

use crate::face::Face;
use crate::instance::{Instance, Logger, Meta, NullSink};
use crate::logger::Status;
use crate::model::Model;
use crate::state::Func;
use crate::vars::{Causality, StartValue, Store, VarType};
use crate::xml::escape;
use std::fmt::Write;
use std::sync::Arc;

/// The value of a [`Model::DOC_SIGNALS`] signal at time `t`, as fmpy's `input=` gives it from
/// the same points: linear between them (continuous), or the value of the last point before `t`
/// (discrete); the first value up to the first point, the last after the last.
fn signal_at(points: &[(f64, f64)], t: f64, discrete: bool) -> f64 {
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return f64::NAN;
    };
    if t <= first.0 {
        return first.1;
    }
    if t > last.0 {
        return last.1;
    }
    let k = points.iter().rposition(|p| p.0 < t).unwrap_or(0);
    let (p0, p1) = (points[k], points[(k + 1).min(points.len() - 1)]);
    if discrete || p1.0 <= p0.0 {
        p0.1
    } else {
        p0.1 + (p1.1 - p0.1) * (t - p0.0) / (p1.0 - p0.0)
    }
}

/// Whether fmpy treats an input as continuous (interpolated) rather than discrete (held).
fn continuous(v: &crate::vars::Variable) -> bool {
    v.vtype == VarType::Real && v.decl.variability == crate::vars::Variability::Continuous
}

/// The Python code that makes the example run of [`Model::DOC_RUN`] again with fmpy:
/// parameters as `start_values`; every input in one `input` array (so fmpy warns about none):
/// the signals of [`Model::DOC_SIGNALS`] at their points, the inputs of `DOC_RUN.set` and the
/// others at their start values, held from start to stop; and the plotted values at the stop
/// time (`t`, `s`: the run) in its last comment.
fn fmpy_call<M: Model>(
    meta: &Arc<Meta<M>>,
    id: &str,
    stop: f64,
    t: &[f64],
    s: &[(String, Vec<f64>)],
) -> String {
    let is_input = |n: &str| {
        meta.table
            .by_name(n)
            .is_some_and(|v| v.decl.causality == Causality::Input)
    };
    let params: Vec<_> = M::DOC_RUN
        .set
        .iter()
        .filter(|(n, _)| !is_input(n))
        .collect();
    let mut py = String::from("import numpy as np\nfrom fmpy import simulate_fmu\n\n");
    let mut args = vec![format!("    \"{id}.fmu\",")];
    if !params.is_empty() {
        let sv: Vec<String> = params
            .iter()
            .map(|(n, x)| format!("\"{n}\": {x:?}"))
            .collect();
        args.push(format!("    start_values={{{}}},", sv.join(", ")));
    }
    let inputs: Vec<&crate::vars::Variable> = meta
        .table
        .vars
        .iter()
        .filter(|v| v.decl.causality == Causality::Input && v.vtype != VarType::String)
        .collect();
    if !inputs.is_empty() {
        let mut times = vec![M::INFO.start_time, stop];
        times.extend(
            M::DOC_SIGNALS
                .iter()
                .flat_map(|(_, p)| p.iter().map(|p| p.0)),
        );
        times.sort_by(f64::total_cmp);
        times.dedup();
        // A row's value holds until the next row: a discrete signal's value at its point.
        let value = |v: &crate::vars::Variable, time: f64| -> f64 {
            if let Some((_, p)) = M::DOC_SIGNALS.iter().find(|(n, _)| *n == v.name) {
                let after = p
                    .iter()
                    .rposition(|q| q.0 <= time)
                    .map_or(p[0].1, |k| p[k].1);
                return if continuous(v) {
                    signal_at(p, time, false)
                } else {
                    after
                };
            }
            if let Some((_, x)) = M::DOC_RUN.set.iter().find(|(n, _)| *n == v.name) {
                return *x;
            }
            match &v.decl.start {
                Some(StartValue::Real(x)) => *x,
                Some(StartValue::Integer(i)) => f64::from(*i),
                Some(StartValue::Boolean(b)) => f64::from(u8::from(*b)),
                _ => 0.0,
            }
        };
        let cell = |v: &crate::vars::Variable, x: f64| match v.vtype {
            VarType::Real => format!("{x:?}"),
            VarType::Boolean => (if x != 0.0 { "True" } else { "False" }).to_string(),
            _ => format!("{}", x as i64),
        };
        let rows: Vec<String> = times
            .iter()
            .map(|&time| {
                let xs: Vec<String> = inputs.iter().map(|v| cell(v, value(v, time))).collect();
                format!("({time:?}, {})", xs.join(", "))
            })
            .collect();
        let dtype: Vec<String> = std::iter::once("(\"time\", float)".to_string())
            .chain(inputs.iter().map(|v| {
                let t = match v.vtype {
                    VarType::Real => "float",
                    VarType::Boolean => "np.bool_",
                    _ => "np.int32",
                };
                format!("(\"{}\", {t})", v.name)
            }))
            .collect();
        let _ = writeln!(
            py,
            "signals = np.array([\n    {},\n], dtype=[{}])",
            rows.join(",\n    "),
            dtype.join(", ")
        );
        args.push("    input=signals,".into());
    }
    // The plot's series are named "<variable> (<unit>)".
    let var = |n: &str| n.split(" (").next().unwrap_or(n).to_string();
    let names: Vec<String> = s.iter().map(|(n, _)| format!("\"{}\"", var(n))).collect();
    args.push(format!("    output=[{}],", names.join(", ")));
    let _ = writeln!(py, "result = simulate_fmu(\n{}\n)", args.join("\n"));
    let _ = writeln!(
        py,
        "print({{name: result[name][-1] for name in result.dtype.names[1:]}})"
    );
    let last: Vec<String> = s
        .iter()
        .map(|(n, v)| {
            let x = v.last().copied().unwrap_or(f64::NAN);
            format!("{} = {x:?}", var(n))
        })
        .collect();
    let _ = write!(
        py,
        "# at {:?} s: {}",
        t.last().copied().unwrap_or(stop),
        last.join(", ")
    );
    py
}

/// How many Real outputs the default-run plot shows at most (the first ones declared).
pub const PLOT_MAX_CURVES: usize = 8;

/// Sample times and named series of a default run.
pub type DefaultRun = (Vec<f64>, Vec<(String, Vec<f64>)>);

/// Runs the model's default experiment in-process, with the values of [`Model::DOC_RUN`] set
/// in initialization mode, and returns the time points and the values of the variables it
/// plots (by default the first [`PLOT_MAX_CURVES`] Real outputs): (name, samples).
pub fn default_run<M: Model>(
    meta: &Arc<Meta<M>>,
    face: &'static Face,
) -> Result<DefaultRun, String> {
    let info = M::INFO;
    let run = M::DOC_RUN;
    let logger = Logger::new(Box::new(NullSink), false);
    let mut inst = Instance::<M>::new(Arc::clone(meta), face, "documentation", logger, None)
        .map_err(|e| e.1)?;
    let err = |s| format!("default run failed with status {s:?}");
    let real = |name: &str| {
        meta.table
            .by_name(name)
            .filter(|v| v.vtype == VarType::Real)
            .ok_or_else(|| format!("DOC_RUN names {name}, which is no Real variable"))
    };
    inst.setup_experiment(Some(info.tolerance), info.start_time, Some(info.stop_time))
        .map_err(err)?;
    inst.enter_initialization_mode().map_err(err)?;
    for (name, x) in run.set {
        let v = real(name)?;
        inst.set_real(&[v.vr], &[*x])
            .map_err(|s| format!("DOC_RUN: setting {name} = {x} failed with status {s:?}"))?;
    }
    let signals = M::DOC_SIGNALS
        .iter()
        .map(|(name, points)| match meta.table.by_name(name) {
            Some(v) if v.decl.causality == Causality::Input && !points.is_empty() => {
                Ok((v, *points))
            }
            _ => Err(format!(
                "DOC_SIGNALS names {name}, which is no input (or gives no points)"
            )),
        })
        .collect::<Result<Vec<_>, _>>()?;
    let apply = |inst: &mut Instance<M>, time: f64| -> Result<(), String> {
        for (v, points) in &signals {
            let x = signal_at(points, time, !continuous(v));
            match v.vtype {
                VarType::Real => inst.set_real(&[v.vr], &[x]),
                VarType::Boolean => inst.set_boolean(&[v.vr], &[x != 0.0]),
                _ => inst.set_integer(&[v.vr], &[x as i32]),
            }
            .map_err(|s| {
                format!(
                    "DOC_SIGNALS: setting {} = {x} failed with status {s:?}",
                    v.name
                )
            })?;
        }
        Ok(())
    };
    apply(&mut inst, info.start_time)?;
    inst.exit_initialization_mode().map_err(err)?;
    let outputs: Vec<&crate::vars::Variable> = if run.plot.is_empty() {
        meta.table
            .vars
            .iter()
            .filter(|v| v.decl.causality == Causality::Output && v.vtype == VarType::Real)
            .take(PLOT_MAX_CURVES)
            .collect()
    } else {
        run.plot.iter().map(|n| real(n)).collect::<Result<_, _>>()?
    };
    let vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let mut times = Vec::new();
    let mut series: Vec<Vec<f64>> = vec![Vec::new(); vrs.len()];
    let mut buf = vec![0.0; vrs.len()];
    let n = ((info.stop_time - info.start_time) / info.step_size).round() as usize;
    for k in 0..=n {
        inst.get_real(&vrs, &mut buf).map_err(err)?;
        times.push(inst.time());
        for (s, &x) in series.iter_mut().zip(&buf) {
            s.push(x);
        }
        if k < n {
            let t = inst.time();
            let h = (info.start_time + (k + 1) as f64 * info.step_size) - t;
            apply(&mut inst, t)?;
            inst.do_step(t, h, true).map_err(err)?;
        }
    }
    Ok((
        times,
        outputs
            .iter()
            .map(|v| match unit_of(v) {
                "" | "1" => v.name.clone(),
                u => format!("{} ({u})", v.name),
            })
            .zip(series)
            .collect(),
    ))
}

/// The unit of a variable, its own or its declared type's ("" for none).
fn unit_of(v: &crate::vars::Variable) -> &'static str {
    v.decl
        .unit
        .or_else(|| {
            v.decl
                .declared_type
                .and_then(crate::units::type_def)
                .map(|t| t.unit)
        })
        .unwrap_or("")
}

/// The display unit of a variable (its own, or its declared type's) with its conversion.
fn display_of(v: &crate::vars::Variable) -> Option<&'static crate::units::DisplayUnit> {
    let name = v.decl.display_unit.or_else(|| {
        v.decl
            .declared_type
            .and_then(crate::units::type_def)
            .and_then(|t| t.display_unit)
    })?;
    crate::units::unit(unit_of(v))?
        .display
        .iter()
        .find(|d| d.name == name)
}

/// `x` with 5 significant digits, trailing zeros dropped (`1.5708`, `90`, `0.0064107`).
pub fn sig5(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return short(x);
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-4..9).contains(&mag) {
        return format!("{x:.4e}");
    }
    let s = format!("{x:.*}", (4 - mag).max(0) as usize);
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// A Real value for the page: in the display unit with the SI value beside it where the
/// variable has a display unit (`90 deg (1.5708 rad)`), else as it is (`10.34`).
fn real_text(v: &crate::vars::Variable, x: f64) -> String {
    match display_of(v) {
        Some(d) => format!(
            "{} {} ({} {})",
            sig5(d.factor * x + d.offset),
            d.name,
            sig5(x),
            unit_of(v)
        ),
        None => format!("{x}"),
    }
}

/// A range for the page, in the display unit where there is one (`[-180, 180] deg`).
fn range_text(v: &crate::vars::Variable) -> String {
    let Some(d) = display_of(v) else {
        return v.range_text();
    };
    let end = |b: Option<f64>, inf: &str| {
        b.map(|x| sig5(d.factor * x + d.offset))
            .unwrap_or_else(|| inf.to_string())
    };
    format!(
        "[{}, {}] {}",
        end(v.decl.min, "-inf"),
        end(v.decl.max, "inf"),
        d.name
    )
}

fn svg_plot(times: &[f64], series: &[(String, Vec<f64>)]) -> String {
    const W: f64 = 720.0;
    const H: f64 = 320.0;
    const L: f64 = 60.0;
    const R: f64 = 180.0;
    const T: f64 = 16.0;
    const B: f64 = 36.0;
    const COLOURS: [&str; 8] = [
        "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
    ];
    let (t0, t1) = (
        times.first().copied().unwrap_or(0.0),
        times.last().copied().unwrap_or(1.0),
    );
    let all = series.iter().flat_map(|s| s.1.iter().copied());
    let (mut lo, mut hi) = all.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    if !(lo.is_finite() && hi.is_finite()) {
        (lo, hi) = (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        lo -= 0.5;
        hi += 0.5;
    }
    let sx = |t: f64| L + (t - t0) / (t1 - t0).max(1e-300) * (W - L - R);
    let sy = |y: f64| T + (hi - y) / (hi - lo) * (H - T - B);
    let mut s = String::new();
    let _ = write!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}" font-family="sans-serif" font-size="11">"#
    );
    let _ = write!(
        s,
        r##"<rect x="{L}" y="{T}" width="{}" height="{}" fill="none" stroke="#888"/>"##,
        W - L - R,
        H - T - B
    );
    for k in 0..=4 {
        let y = lo + (hi - lo) * k as f64 / 4.0;
        let _ = write!(
            s,
            r#"<text x="{}" y="{:.1}" text-anchor="end">{}</text>"#,
            L - 4.0,
            sy(y) + 4.0,
            short(y)
        );
        let t = t0 + (t1 - t0) * k as f64 / 4.0;
        let _ = write!(
            s,
            r#"<text x="{:.1}" y="{}" text-anchor="middle">{}</text>"#,
            sx(t),
            H - B + 14.0,
            short(t)
        );
    }
    let _ = write!(
        s,
        r#"<text x="{:.1}" y="{}" text-anchor="middle">time (s)</text>"#,
        (L + W - R) / 2.0,
        H - 6.0
    );
    // At most ~600 points per curve keeps the page small.
    let stride = (times.len() / 600).max(1);
    for (i, (name, ys)) in series.iter().enumerate() {
        let c = COLOURS[i % COLOURS.len()];
        let pts: Vec<String> = times
            .iter()
            .zip(ys)
            .step_by(stride)
            .map(|(&t, &y)| format!("{:.1},{:.1}", sx(t), sy(y)))
            .collect();
        let _ = write!(
            s,
            r#"<polyline fill="none" stroke="{c}" stroke-width="1.5" points="{}"/>"#,
            pts.join(" ")
        );
        let ly = T + 14.0 * (i as f64 + 1.0);
        let _ = write!(
            s,
            r#"<line x1="{}" y1="{ly}" x2="{}" y2="{ly}" stroke="{c}" stroke-width="2"/><text x="{}" y="{}">{}</text>"#,
            W - R + 10.0,
            W - R + 30.0,
            W - R + 34.0,
            ly + 4.0,
            escape(name)
        );
    }
    s.push_str("</svg>");
    s
}

fn short(x: f64) -> String {
    let s = format!("{x:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.').to_string();
    if s == "-0" {
        "0".into()
    } else {
        s
    }
}

/// The whole documentation page, in the words of `face`'s standard (the page packed into
/// that face's FMU).
pub fn documentation<M: Model>(meta: &Arc<Meta<M>>, face: &'static Face) -> Result<String, String> {
    let info = M::INFO;
    let e = escape;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}}\
         table{{border-collapse:collapse;font-size:90%}}td,th{{border:1px solid #ccc;padding:2px 6px;\
         text-align:left;vertical-align:top}}th{{background:#eee}}code{{font-size:95%}}</style>\n\
         </head>\n<body>\n<h1>{}</h1>\n<p>{}</p>\n",
        e(info.model_name),
        e(info.model_name),
        e(info.description)
    );
    let interfaces = match meta.table.event_indicators {
        Some(nz) => format!(
            "{} Co-Simulation and Model Exchange ({} continuous states, {nz} event \
             indicators)",
            face.standard,
            meta.table.states().len()
        ),
        None => format!("{} Co-Simulation", face.standard),
    };
    let _ = writeln!(
        h,
        "<p>{interfaces}, model identifier <code>{}</code>, version {}, GUID <code>{}</code>. \
         Default experiment: {} s to {} s, communication step {} s.</p>",
        e(info.model_identifier),
        e(info.version),
        e(&meta.guid),
        info.start_time,
        info.stop_time,
        info.step_size
    );
    if let Some(file) = info.parameter_file {
        let _ = writeln!(
            h,
            "<p>Change parameters through FMI: in your tool's parameter dialog, or with \
             <code>{set}</code> (and the other setters) before \
             <code>{exit}</code>. The parameters' start values, which \
             tools show, are the declared <code>start</code> values in \
             <code>modelDescription.xml</code>; the FMU also ships them as \
             <code>resources/{f}</code> and reads that file at instantiation. Do not edit it: \
             an edited file still takes effect, but every tool keeps showing the declared \
             start values, so the FMU warns at instantiation (<code>{warning}</code>, \
             category <code>logStatusWarning</code>) naming each value of the file that \
             differs from its declared start.</p>",
            f = e(file),
            set = (face.func)(Func::SetReal),
            exit = (face.func)(Func::ExitInitializationMode),
            warning = (face.status)(Status::Warning)
        );
    }
    if !M::EQUATIONS_HTML.is_empty() {
        let _ = write!(h, "<h2>Model</h2>\n{}\n", M::EQUATIONS_HTML);
    }
    let run = M::DOC_RUN;
    // With nothing set and no signals, the page's run is the default experiment, what a tool
    // runs; else it is an example run, and the page gives the fmpy call that makes it again.
    let example = !run.set.is_empty() || !M::DOC_SIGNALS.is_empty();
    h.push_str(if !example {
        "<h2>Default run</h2>\n"
    } else {
        "<h2>Example run</h2>\n"
    });
    let mut what = format!(
        "The default experiment, {} s to {} s at a communication step of {} s",
        info.start_time, info.stop_time, info.step_size
    );
    if !run.set.is_empty() {
        let set: Vec<String> = run
            .set
            .iter()
            .map(|(n, x)| match meta.table.by_name(n) {
                Some(v) if display_of(v).is_some() => format!("{n} = {}", real_text(v, *x)),
                Some(v) => format!("{n} = {x} {}", unit_of(v)).trim_end().to_string(),
                None => format!("{n} = {x}"),
            })
            .collect();
        let _ = write!(
            what,
            ", with {} (not their declared start values: set in initialization mode, inputs \
             held)",
            set.join(", ")
        );
    }
    if !M::DOC_SIGNALS.is_empty() {
        let sig: Vec<String> = M::DOC_SIGNALS
            .iter()
            .map(|(n, p)| {
                let pts: Vec<String> = p
                    .iter()
                    .map(|(t, x)| format!("{} at {t} s", sig5(*x)))
                    .collect();
                let how = match meta.table.by_name(n) {
                    Some(v) if continuous(v) => "linear between the points",
                    _ => "steps: each value from its time on",
                };
                format!("{n}: {} ({how})", pts.join(", "))
            })
            .collect();
        let _ = write!(what, ", the inputs driven by signals: {}", sig.join("; "));
    }
    let _ = writeln!(h, "<p>{}. {}</p>", e(&what), e(run.caption));
    match default_run::<M>(meta, face) {
        Ok((t, s)) => {
            h.push_str(&svg_plot(&t, &s));
            h.push('\n');
            if example {
                let _ = writeln!(
                    h,
                    "<p>The same run in fmpy (Python), from the folder of <code>{id}.fmu</code>; \
                     parameters through <code>start_values</code>, inputs through \
                     <code>input</code> (fmpy interpolates between the rows); it prints the \
                     values of the last comment:</p>\n<pre class=\"fmpy-example\"><code>{}</code></pre>",
                    e(&fmpy_call(meta, info.model_identifier, info.stop_time, &t, &s)),
                    id = e(info.model_identifier)
                );
            }
        }
        Err(err) => {
            let _ = writeln!(h, "<p>The default run failed: {}</p>", e(&err));
        }
    }
    h.push_str(
        "<h2>Variables</h2>\n<table>\n<tr><th>name</th><th>value reference</th><th>causality</th>\
         <th>variability</th><th>type</th><th>unit</th><th>start</th><th>range</th>\
         <th>description</th></tr>\n",
    );
    for v in &meta.table.vars {
        let d = &v.decl;
        let ty = match &v.vtype {
            VarType::Enumeration(t) => format!("Enumeration {t}"),
            t => t.store().name().to_string(),
        };
        let unit = unit_of(v);
        let item = |t: &str, x: i32| {
            meta.table
                .enum_type(t)
                .and_then(|e| e.items.iter().find(|it| it.1 == x))
                .map(|it| format!("{x} ({})", it.0))
        };
        let start = match (&d.start, &v.vtype) {
            (Some(StartValue::String(s)), _) => format!("\"{s}\""),
            (Some(StartValue::Integer(x)), VarType::Enumeration(t)) => {
                item(t, *x).unwrap_or_else(|| x.to_string())
            }
            (Some(StartValue::Real(x)), _) => real_text(v, *x),
            (Some(s), _) => s.to_string(),
            (None, _) => String::new(),
        };
        let range = if d.min.is_some() || d.max.is_some() {
            range_text(v)
        } else {
            String::new()
        };
        let store = match v.vtype.store() {
            Store::Real => "R",
            Store::Integer => "I",
            Store::Boolean => "B",
            Store::String => "S",
        };
        let _ = writeln!(
            h,
            "<tr><td><code>{}</code></td><td>{store}{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            e(&v.name),
            v.vr,
            d.causality.as_str(),
            d.variability.as_str(),
            e(&ty),
            e(unit),
            e(&start),
            e(&range),
            e(&d.description)
        );
    }
    h.push_str("</table>\n");
    if !meta.table.enums.is_empty() {
        h.push_str(
            "<h2>Enumerations</h2>\n<table>\n<tr><th>type</th><th>value</th><th>item</th>\
             <th>description</th></tr>\n",
        );
        for en in &meta.table.enums {
            for (name, value, desc) in &en.items {
                let _ = writeln!(
                    h,
                    "<tr><td><code>{}</code></td><td>{value}</td><td><code>{}</code></td>\
                     <td>{}</td></tr>",
                    e(&en.name),
                    e(name),
                    e(desc)
                );
            }
        }
        h.push_str("</table>\n");
    }
    if h.to_lowercase().contains("the paper") {
        h.push_str(&format!("<h2>The paper</h2>\n<p>{}</p>\n", e(PAPER)));
    }
    h.push_str("</body>\n</html>\n");
    Ok(h)
}

/// The paper the models follow, cited in full on every page that names it (its text names no
/// venue or year).
pub const PAPER: &str = "\"The paper\" is Ricardo González Camarero, Thomas Hulin, Bernhard \
    Vodermayer, \"The STAMAS Simulator: A Kinematics and Dynamics Simulator for an Astronaut's \
    Leg and Hand Exoskeleton\" (research funded by the EU Seventh Framework Programme \
    FP7/2007-2013, grant 312815 STAMAS).";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vars::{Decl, Table};

    #[test]
    fn values_show_in_display_units_with_the_si_value_beside() {
        assert_eq!(sig5(std::f64::consts::FRAC_PI_2), "1.5708");
        assert_eq!(sig5(90.00000000000001), "90");
        assert_eq!(sig5(-0.0064107391), "-0.0064107");
        assert_eq!(sig5(10.34), "10.34");
        assert_eq!(sig5(2.5e-7), "2.5000e-7");
        let mut t = Table::new();
        let _ = t.real(
            "q",
            Decl::parameter()
                .typ("Angle")
                .start(std::f64::consts::FRAC_PI_2)
                .range(-std::f64::consts::PI, std::f64::consts::PI)
                .desc("q"),
        );
        let _ = t.real(
            "m",
            Decl::parameter()
                .typ("Mass")
                .start(10.34)
                .range(0.0, 100.0)
                .desc("m"),
        );
        let (q, m) = (&t.vars[0], &t.vars[1]);
        assert_eq!(
            real_text(q, std::f64::consts::FRAC_PI_2),
            "90 deg (1.5708 rad)"
        );
        assert_eq!(range_text(q), "[-180, 180] deg");
        assert_eq!(real_text(m, 10.34), "10.34");
        assert_eq!(range_text(m), "[0, 100]");
    }
}
