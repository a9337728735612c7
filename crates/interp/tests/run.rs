//! The interpreter runs translated glman GLSL: each test translates a
//! shader pair written for it with shadelab's translator, runs a stage on
//! chosen inputs and checks the outputs against values worked out by hand.

use glam::{Mat4, Vec2, Vec3, Vec4};
use naga::{Binding, BuiltIn, ResourceBinding, ShaderStage};
use shadelab_glsl::state::StateBlock;
use shadelab_glsl::{ShaderProgram, Source};
use shadelab_interp::{Interpreter, Neighbour, NoTextures, Outcome, Quad, Value};
use shadelab_light::{LightModel, Materials, Rules};

fn translate(vertex: &str, fragment: &str) -> ShaderProgram {
    let vertex = Source::new("t.vert", vertex);
    let fragment = Source::new("t.frag", fragment);
    shadelab_glsl::translate(&vertex, &fragment).unwrap_or_else(|e| panic!("{e}"))
}

/// A state block with `model_view` and `projection`.
fn state(model_view: Mat4, projection: Mat4) -> StateBlock {
    let model = LightModel::default();
    StateBlock::new(
        model_view,
        projection,
        Mat4::IDENTITY,
        Vec4::ONE,
        Vec2::new(64.0, 64.0),
        &Materials::default(),
        &[],
        &model,
        Rules::OPENGL,
    )
}

fn binding(n: u32) -> ResourceBinding {
    ResourceBinding { group: 0, binding: n }
}

/// Runs `stage` of `program` with the inputs `by_binding` gives each of its
/// inputs, and returns the outputs by binding.
fn run(
    program: &ShaderProgram,
    stage: ShaderStage,
    buffers: &[(ResourceBinding, &[u8])],
    by_binding: impl Fn(&Binding) -> Value,
    quad: Option<&dyn Fn(bool) -> Quad>,
) -> Option<Vec<(Binding, Value)>> {
    let module = match stage {
        ShaderStage::Vertex => &program.vertex.module,
        _ => &program.fragment.module,
    };
    let interp = Interpreter::new(module, stage, buffers).unwrap();
    let inputs: Vec<Value> = interp.inputs().iter().map(|(b, _)| by_binding(b)).collect();
    let quad = quad.map(|q| q(true));
    match interp.run(&inputs, &NoTextures, quad.as_ref(), None).unwrap_or_else(|e| panic!("{e} at {:?}", e.span)) {
        Outcome::Output(values) => Some(interp.outputs().into_iter().map(|(b, _)| b).zip(values).collect()),
        Outcome::Discarded => None,
    }
}

fn output(outputs: &[(Binding, Value)], binding: &Binding) -> Vec<f32> {
    outputs
        .iter()
        .find(|(b, _)| b == binding)
        .map(|(_, v)| v.floats())
        .unwrap_or_else(|| panic!("no {binding:?} in {outputs:?}"))
}

/// A fragment stage's inputs: every varying `varying`, gl_FragCoord at a
/// fixed place, a front face.
fn fragment_inputs(interp: &Interpreter<'_>, varying: &[f32]) -> Vec<Value> {
    let input = |b: &Binding| match b {
        Binding::Location { .. } => Value::from_f32s(varying),
        Binding::BuiltIn(BuiltIn::FrontFacing) => Value::Scalar(shadelab_interp::Scalar::Bool(true)),
        _ => Value::from_f32s(&[10.5, 20.5, 0.5, 1.0]),
    };
    interp.inputs().iter().map(|(b, _)| input(b)).collect()
}

const POSITION: Binding = Binding::BuiltIn(BuiltIn::Position { invariant: false });

/// The location of input or output `n`, whatever its interpolation.
fn is_location(b: &Binding, n: u32) -> bool {
    matches!(b, Binding::Location { location, .. } if *location == n)
}

fn find(outputs: &[(Binding, Value)], n: u32) -> Vec<f32> {
    outputs
        .iter()
        .find(|(b, _)| is_location(b, n))
        .map(|(_, v)| v.floats())
        .unwrap_or_else(|| panic!("no location {n} in {outputs:?}"))
}

#[test]
fn a_vertex_shader_transforms_gl_vertex_by_the_state_matrices() {
    let program = translate(
        "#version 120\nvarying vec3 vN;\nvoid main() { vN = gl_NormalMatrix * gl_Normal; gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex; }\n",
        "#version 120\nvarying vec3 vN;\nvoid main() { gl_FragColor = vec4(normalize(vN), 1.); }\n",
    );
    let model_view = Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)) * Mat4::from_rotation_y(0.5);
    let projection = Mat4::from_cols(
        Vec4::new(1.2, 0.0, 0.0, 0.0),
        Vec4::new(0.0, 1.5, 0.0, 0.0),
        Vec4::new(0.0, 0.0, -1.1, -1.0),
        Vec4::new(0.0, 0.0, -1.05, 0.0),
    );
    let block = state(model_view, projection);
    let buffers = [(binding(0), block.as_bytes())];
    let vertex = Vec3::new(0.25, -0.5, 1.0);
    let normal = Vec3::new(0.0, 0.6, 0.8);
    let outputs = run(
        &program,
        ShaderStage::Vertex,
        &buffers,
        |b| match b {
            Binding::Location { location: 0, .. } => Value::from_f32s(&vertex.to_array()),
            Binding::Location { location: 1, .. } => Value::from_f32s(&normal.to_array()),
            other => panic!("unexpected input {other:?}"),
        },
        None,
    )
    .unwrap();
    // The translator's epilogue maps OpenGL's depth to wgpu's: z' = (z + w)/2.
    let clip = projection * model_view * vertex.extend(1.0);
    let want = [clip.x, clip.y, (clip.z + clip.w) / 2.0, clip.w];
    let got = output(&outputs, &POSITION);
    for (g, w) in got.iter().zip(want) {
        assert!((g - w).abs() < 1e-5, "{got:?} vs {want:?}");
    }
    let n = glam::Mat3::from_mat4(model_view).inverse().transpose() * normal;
    let got = find(&outputs, 0);
    assert!((Vec3::from_slice(&got) - n).length() < 1e-5, "{got:?} vs {n}");
}

/// A fragment shader of control flow: a loop with `continue` and `break`,
/// a `switch` with fall-through, an `inout` function argument, `discard`.
const CONTROL: &str = "#version 330 compatibility
in vec2 vST;
out vec4 fColor;
void bump(inout float x, float by) { x += by; }
float steps(int n) {
    float s = 0.;
    for (int i = 0; i < 100; i++) {
        if (i == n) break;
        if (i % 2 == 1) continue;
        s += float(i);
    }
    return s;
}
void main() {
    if (vST.x < 0.) discard;
    float a = steps(7);          // 0 + 2 + 4 + 6 = 12
    int k = int(vST.y * 4.);
    float b = 0.;
    switch (k) {
        case 1: b += 1.;         // falls through
        case 2: b += 2.; break;
        default: b = 10.;
    }
    bump(a, 0.5);
    fColor = vec4(a / 100., b / 10., float(k) / 10., 1.);
}
";

/// A vertex shader passing the texture coordinate on, for the fragment
/// shaders that read `vST`.
const ST_VERTEX: &str =
    "#version 330 compatibility\nout vec2 vST;\nvoid main() { vST = gl_MultiTexCoord0.st; gl_Position = gl_Vertex; }\n";

#[test]
fn control_flow_runs_as_glsl_defines_it() {
    let program = translate(ST_VERTEX, CONTROL);
    let block = state(Mat4::IDENTITY, Mat4::IDENTITY);
    let buffers = [(binding(0), block.as_bytes())];
    let at = |st: [f32; 2]| {
        run(
            &program,
            ShaderStage::Fragment,
            &buffers,
            |b| match b {
                Binding::Location { .. } => Value::from_f32s(&st),
                Binding::BuiltIn(BuiltIn::Position { .. }) => Value::from_f32s(&[10.5, 20.5, 0.5, 1.0]),
                Binding::BuiltIn(BuiltIn::FrontFacing) => Value::Scalar(shadelab_interp::Scalar::Bool(true)),
                other => panic!("unexpected input {other:?}"),
            },
            None,
        )
    };
    // k = 1: case 1 falls into case 2: b = 3.
    let colour = find(&at([0.5, 0.3]).unwrap(), 0);
    assert_eq!(colour, vec![0.125, 0.3, 0.1, 1.0]);
    // k = 2: b = 2; k = 3: the default, b = 10.
    assert_eq!(find(&at([0.5, 0.6]).unwrap(), 0)[1], 0.2);
    assert_eq!(find(&at([0.5, 0.9]).unwrap(), 0)[1], 1.0);
    assert!(at([-0.5, 0.5]).is_none(), "discarded");
}

#[test]
fn derivatives_are_differences_across_the_quad() {
    let vertex = "#version 330 compatibility\nout vec2 vST;\nvoid main() { vST = gl_MultiTexCoord0.st; gl_Position = gl_Vertex; }\n";
    // dFdx of a square: the difference of the squares across the quad's row.
    let fragment = "#version 330 compatibility\nin vec2 vST;\nout vec4 fColor;\nvoid main() { float q = vST.x * vST.x; fColor = vec4(dFdx(q), dFdy(vST.y), fwidth(vST.x), 1.); }\n";
    let program = translate(vertex, fragment);
    let block = state(Mat4::IDENTITY, Mat4::IDENTITY);
    let buffers = [(binding(0), block.as_bytes())];
    let inputs = |st: [f32; 2], y: f32| {
        move |b: &Binding| match b {
            Binding::Location { .. } => Value::from_f32s(&st),
            Binding::BuiltIn(BuiltIn::Position { .. }) => Value::from_f32s(&[10.5, y, 0.5, 1.0]),
            Binding::BuiltIn(BuiltIn::FrontFacing) => Value::Scalar(shadelab_interp::Scalar::Bool(true)),
            other => panic!("unexpected input {other:?}"),
        }
    };
    let interp = Interpreter::new(&program.fragment.module, ShaderStage::Fragment, &buffers).unwrap();
    assert_eq!(interp.derivatives(), shadelab_interp::Derivatives::Expressions);
    let list = |f: &dyn Fn(&Binding) -> Value| interp.inputs().iter().map(|(b, _)| f(b)).collect::<Vec<_>>();
    let own = list(&inputs([0.5, 0.25], 20.5));
    // The neighbour to the right at s = 0.75; the one above (wgpu's y − 1,
    // so before the fragment) at t = 0.5: OpenGL's dFdy is t(up) − t.
    let quad = Quad {
        horizontal: Neighbour { inputs: list(&inputs([0.75, 0.25], 20.5)), after: true },
        vertical: Neighbour { inputs: list(&inputs([0.5, 0.5], 19.5)), after: false },
    };
    let Outcome::Output(out) = interp.run(&own, &NoTextures, Some(&quad), None).unwrap() else { panic!("discarded") };
    // 0.75² − 0.5² = 0.3125; the translator negates wgpu's dFdy (y down) to
    // OpenGL's: 0.25 − 0.5 along wgpu's y is −0.25, so +0.25.
    assert_eq!(out[0].floats(), vec![0.3125, 0.25, 0.25, 1.0]);
    // Without the quad, derivatives are 0.
    let Outcome::Output(out) = interp.run(&own, &NoTextures, None, None).unwrap() else { panic!("discarded") };
    assert_eq!(out[0].floats(), vec![0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn a_runaway_loop_stops_with_an_error_at_the_loop() {
    let vertex =
        "#version 330 compatibility\nout float vX;\nvoid main() { vX = gl_Vertex.x; gl_Position = gl_Vertex; }\n";
    let fragment = "#version 330 compatibility\nin float vX;\nout vec4 fColor;\nvoid main() { float s = 0.; while (vX < 1.) { s += 1.; } fColor = vec4(s); }\n";
    let program = translate(vertex, fragment);
    let block = state(Mat4::IDENTITY, Mat4::IDENTITY);
    let buffers = [(binding(0), block.as_bytes())];
    let interp = Interpreter::new(&program.fragment.module, ShaderStage::Fragment, &buffers).unwrap();
    let inputs = fragment_inputs(&interp, &[0.0]);
    let error = interp.run(&inputs, &NoTextures, None, None).unwrap_err();
    assert_eq!(error.kind, shadelab_interp::ErrorKind::RunawayLoop);
    let span = error.span.expect("the loop's place");
    assert!(program.fragment.glsl[span].contains("while"), "the span points at the loop");
}

/// Collects what a tracer hears: each store's name, value and the user's
/// line it maps to.
#[derive(Default)]
struct Stores {
    seen: Vec<(String, String, naga::Span)>,
    branches: Vec<bool>,
    loops: Vec<u64>,
}

impl shadelab_interp::Tracer for Stores {
    fn store(&mut self, name: Option<&str>, span: naga::Span, value: &Value) {
        self.seen.push((name.unwrap_or("?").to_string(), value.to_string(), span));
    }
    fn branch(&mut self, _span: naga::Span, taken: bool) {
        self.branches.push(taken);
    }
    fn looped(&mut self, _span: naga::Span, iterations: u64) {
        self.loops.push(iterations);
    }
}

#[test]
fn a_tracer_hears_each_store_at_the_users_line() {
    let program = translate(ST_VERTEX, CONTROL);
    let block = state(Mat4::IDENTITY, Mat4::IDENTITY);
    let buffers = [(binding(0), block.as_bytes())];
    let interp = Interpreter::new(&program.fragment.module, ShaderStage::Fragment, &buffers).unwrap();
    let inputs = fragment_inputs(&interp, &[0.5, 0.3]);
    let mut stores = Stores::default();
    interp.run(&inputs, &NoTextures, None, Some(&mut stores)).unwrap();
    // `int k = …` is line 17 of CONTROL, `float b = 0.;` line 18; the
    // switch's `case 1` adds 1 (line 20), `case 2` 2 (line 21).
    let line_of = |name: &str, value: &str| {
        let (_, _, span) = stores
            .seen
            .iter()
            .find(|(n, v, _)| n == name && v == value)
            .unwrap_or_else(|| panic!("no store {name} = {value} in {:?}", stores.seen));
        program.fragment.place(span.to_range().unwrap().start).unwrap().1
    };
    assert_eq!(line_of("k", "1"), 17);
    assert_eq!(line_of("b", "0"), 18);
    assert_eq!(line_of("b", "1"), 20);
    assert_eq!(line_of("b", "3"), 21);
    // The loop of steps(7) ran 8 times (i = 0 … 7, breaking at 7).
    assert!(stores.loops.contains(&8), "{:?}", stores.loops);
    assert!(stores.branches.contains(&true) && stores.branches.contains(&false));
}

/// The little-endian words of `bytes` as floats.
fn floats(bytes: &[u8]) -> Vec<f32> {
    bytes.chunks_exact(4).map(|w| f32::from_le_bytes([w[0], w[1], w[2], w[3]])).collect()
}

#[test]
fn compute_stages_read_and_write_storage_buffers_as_the_device_holds_them() {
    use shadelab_glsl::geometry_stage::{
        DRAW_INDICES_BINDING, EMITTED_BINDING, FIRST_ATTRIBUTE_BINDING, GeometryParams, PARAMS_BINDING,
        PRIMITIVES_BINDING, RECORDS_BINDING,
    };
    use shadelab_interp::Memory;
    let source = |path: &str, text: &str| Source::new(path, text);
    let program = shadelab_glsl::translate_geometry(
        &source("t.vert", "#version 330 compatibility\nvoid main() { gl_Position = 2. * gl_Vertex; }\n"),
        &source(
            "t.geom",
            "#version 330 compatibility\nlayout(triangles) in;\nlayout(triangle_strip, max_vertices = 3) out;\n\
             void main() { for (int i = 0; i < 3; i++) { gl_Position = gl_in[i].gl_Position + vec4(i); EmitVertex(); } }\n",
        ),
        &source("t.frag", "#version 330 compatibility\nvoid main() { gl_FragColor = vec4(1.); }\n"),
        &Default::default(),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    let g = program.geometry.as_ref().expect("a geometry stage");
    let group1 = |binding| ResourceBinding { group: 1, binding };
    let block = state(Mat4::IDENTITY, Mat4::IDENTITY);
    let positions: Vec<u8> =
        [1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0].iter().flat_map(|f| f.to_le_bytes()).collect();
    let mut params = GeometryParams { vertex_count: 3, primitive_count: 1, ..Default::default() };
    params.attribute_stride[0] = 3;
    let buffers = [
        (binding(0), block.as_bytes()),
        (group1(PARAMS_BINDING), params.as_bytes()),
        (group1(FIRST_ATTRIBUTE_BINDING), positions.as_slice()),
    ];
    // The vertex stage: one record of `vertex_slots` vec4s per vertex.
    let mut memory = Memory::default();
    memory.insert(group1(RECORDS_BINDING), vec![0; 3 * g.vertex_slots as usize * 16]);
    let vertex = Interpreter::new(&g.vertex.module, ShaderStage::Compute, &buffers).unwrap();
    vertex.dispatch(3, &mut memory, &NoTextures).unwrap_or_else(|e| panic!("{e}"));
    let records = memory.bytes(group1(RECORDS_BINDING)).unwrap().to_vec();
    let slot0 = |v: usize| floats(&records[v * g.vertex_slots as usize * 16..][..16]);
    assert_eq!(slot0(0), [2.0, 4.0, 6.0, 2.0], "gl_Position = 2 gl_Vertex, w 1 doubled");
    assert_eq!(slot0(2), [14.0, 16.0, 18.0, 2.0]);
    // The geometry stage: the primitive's three vertices emitted at records
    // 1..=3 (0 is the unused slots' place), their triangle's indices.
    let indices: Vec<u8> = [0u32, 1, 2].iter().flat_map(|i| i.to_le_bytes()).collect();
    let buffers = [
        (binding(0), block.as_bytes()),
        (group1(PARAMS_BINDING), params.as_bytes()),
        (group1(RECORDS_BINDING), records.as_slice()),
        (group1(PRIMITIVES_BINDING), indices.as_slice()),
    ];
    let mut memory = Memory::default();
    memory.insert(group1(EMITTED_BINDING), vec![0; 4 * g.emitted_slots as usize * 16]);
    memory.insert(group1(DRAW_INDICES_BINDING), vec![0; 3 * 4]);
    let geometry = Interpreter::new(&g.geometry.module, ShaderStage::Compute, &buffers).unwrap();
    geometry.dispatch(1, &mut memory, &NoTextures).unwrap_or_else(|e| panic!("{e}"));
    let draw: Vec<u32> = memory
        .bytes(group1(DRAW_INDICES_BINDING))
        .unwrap()
        .chunks_exact(4)
        .map(|w| u32::from_le_bytes(w.try_into().unwrap()))
        .collect();
    assert_eq!(draw, [1, 2, 3]);
    let emitted = floats(memory.bytes(group1(EMITTED_BINDING)).unwrap());
    let record = |e: usize| emitted[e * g.emitted_slots as usize * 4..][..4].to_vec();
    // Vertex 2 plus 2, its depth wgpu's: (z + w) / 2.
    assert_eq!(record(3), [16.0, 18.0, (20.0 + 4.0) / 2.0, 4.0]);
}
