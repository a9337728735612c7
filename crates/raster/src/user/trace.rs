//! A fragment's trace for `explain`: the interpreter's events, placed on
//! the user's lines and gathered line by line.

use shadelab_interp::{Tracer, Value};

use crate::explain::{TraceKind, TraceLine};

/// What the tracer heard, in order, with the spans naga gave it.
#[derive(Default)]
pub(super) struct Collector {
    events: Vec<(naga::Span, TraceKind, String)>,
}

impl Tracer for Collector {
    fn store(&mut self, name: Option<&str>, span: naga::Span, value: &Value) {
        // The translator's own variables (`shadelab_…`) are not the user's,
        // but for `gl_FragColor`, which it renames.
        let name = match name.unwrap_or("?") {
            "shadelab_FragColor" => "gl_FragColor",
            name => name,
        };
        if !name.starts_with("shadelab") {
            self.events.push((span, TraceKind::Store(name.to_string()), value.to_string()));
        }
    }

    fn branch(&mut self, span: naga::Span, taken: bool) {
        let taken = if taken { "taken" } else { "not taken" };
        self.events.push((span, TraceKind::Branch, taken.to_string()));
    }

    fn looped(&mut self, span: naga::Span, iterations: u64) {
        self.events.push((span, TraceKind::Loop, format!("{iterations} iterations")));
    }
}

impl Collector {
    /// The events on the user's lines of `stage` (generated code left
    /// out), one [`TraceLine`] per line and kind, ordered by file and line.
    pub(super) fn lines(self, stage: &shadelab_glsl::Stage) -> Vec<TraceLine> {
        let mut lines: Vec<TraceLine> = Vec::new();
        for (span, what, value) in self.events {
            let Some((file, line, _)) = span.to_range().and_then(|r| stage.place(r.start)) else { continue };
            match lines.iter_mut().find(|l| l.line == line && l.file == file && l.what == what) {
                Some(existing) => {
                    existing.count += 1;
                    if existing.values.len() < TraceLine::SHOWN {
                        existing.values.push(value);
                    }
                }
                None => lines.push(TraceLine { file: file.to_path_buf(), line, what, values: vec![value], count: 1 }),
            }
        }
        lines.sort_by(|a, b| (&a.file, a.line).cmp(&(&b.file, b.line)));
        lines
    }
}
