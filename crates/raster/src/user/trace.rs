//! A fragment's trace for `explain`: the interpreter's events, placed on
//! the user's lines and gathered line by line.

use shadelab_interp::{Computed, Tracer, Value};

use crate::detail::{TraceKind, TraceLine};

/// What the tracer heard, gathered as it goes by the user's line (a
/// runaway loop is heard a million times: each line keeps its first
/// values and a count).
pub(super) struct Collector<'s> {
    stage: &'s shadelab_glsl::Stage,
    lines: Vec<TraceLine>,
}

impl Tracer for Collector<'_> {
    /// Results of built-in functions and of the user's functions (other
    /// expressions show through the variables they are stored in).
    fn value(&mut self, _: Option<naga::Handle<naga::Function>>, what: &Computed<'_>, span: naga::Span, value: &Value) {
        let name = match what {
            Computed::Builtin(name) => name.as_str(),
            Computed::Call(name) if !name.starts_with("shadelab") => name,
            _ => return,
        };
        self.heard(span, TraceKind::Value(name.to_string()), || value.to_string());
    }

    fn store(&mut self, name: Option<&str>, span: naga::Span, value: &Value) {
        // The translator's own variables (`shadelab_…`) are not the user's,
        // but for `gl_FragColor`, which it renames; an unnamed one is the
        // front end's temporary (a `?:`'s result).
        let name = match name {
            Some("shadelab_FragColor") => "gl_FragColor",
            Some(name) => name,
            None => return,
        };
        if !name.starts_with("shadelab") {
            self.heard(span, TraceKind::Store(name.to_string()), || value.to_string());
        }
    }

    fn branch(&mut self, span: naga::Span, taken: bool) {
        let taken = if taken { "taken" } else { "not taken" };
        self.heard(span, TraceKind::Branch, || taken.to_string());
    }

    fn looped(&mut self, span: naga::Span, iterations: u64) {
        self.heard(span, TraceKind::Loop, || format!("{iterations} iterations"));
    }
}

impl<'s> Collector<'s> {
    /// A collector placing what it hears in `stage`'s user files.
    pub(super) fn new(stage: &'s shadelab_glsl::Stage) -> Collector<'s> {
        Collector { stage, lines: Vec::new() }
    }

    /// One event at `span` (generated code's are left out): a new line,
    /// or one more time on a line, its value kept while fewer than
    /// [`TraceLine::SHOWN`] are.
    fn heard(&mut self, span: naga::Span, what: TraceKind, value: impl FnOnce() -> String) {
        let Some((file, line, _)) = span.to_range().and_then(|r| self.stage.place(r.start)) else { return };
        match self.lines.iter_mut().find(|l| l.line == line && l.what == what && l.file == file) {
            Some(existing) => {
                existing.count += 1;
                if existing.values.len() < TraceLine::SHOWN {
                    existing.values.push(value());
                }
            }
            None => {
                self.lines.push(TraceLine { file: file.to_path_buf(), line, what, values: vec![value()], count: 1 })
            }
        }
    }

    /// One [`TraceLine`] per line and kind, ordered by file and line (on a
    /// line, in the order they first happened). A result stored as it is
    /// on its line shows once, as the store.
    pub(super) fn lines(self) -> Vec<TraceLine> {
        let mut lines = self.lines;
        let stored = |l: &TraceLine| {
            lines.iter().any(|s| {
                matches!(s.what, TraceKind::Store(_)) && s.line == l.line && s.file == l.file && s.values == l.values
            })
        };
        let keep: Vec<bool> = lines.iter().map(|l| !matches!(l.what, TraceKind::Value(_)) || !stored(l)).collect();
        let mut kept = keep.iter();
        lines.retain(|_| *kept.next().unwrap_or(&true));
        lines.sort_by(|a, b| (&a.file, a.line).cmp(&(&b.file, b.line)));
        lines
    }
}
