//! Running an entry point: the module-scope state decoded once
//! ([`Interpreter`]), and per invocation the call frames, statements,
//! memory and control flow.

use naga::{
    AddressSpace, Binding, Block, Expression, Function, Handle, Module, ShaderStage, Span, Statement, TypeInner,
};

use crate::memory::{Memory, writable};
use crate::textures::Textures;
use crate::trace::{Computed, Tracer};
use crate::value::{PartMut, Pointer, Root, Scalar, Value, Vector};
use crate::{Error, ErrorKind, MAX_CALL_DEPTH, MAX_ITERATIONS};

/// The bytes of each uniform buffer and read-only storage buffer the
/// module reads, by binding.
pub type Buffers<'a> = &'a [(naga::ResourceBinding, &'a [u8])];

/// An entry point ready to run: its module, and the module-scope values
/// (constants, uniform blocks decoded from their bytes, the initial values
/// of private variables).
#[derive(Debug)]
pub struct Interpreter<'m> {
    pub(crate) module: &'m Module,
    pub(crate) entry: &'m naga::EntryPoint,
    /// Each global expression's value (constants and initializers).
    pub(crate) constants: Vec<Option<Value>>,
    /// Each global variable's shared value: a uniform block, or a texture or
    /// sampler handle (`None` for private variables).
    shared: Vec<Option<Value>>,
    /// Each private global variable's initial value.
    private: Vec<Option<Value>>,
    /// Which derivatives the module takes (see [`Quad`]).
    derivatives: Derivatives,
}

/// Which derivatives a module takes: only then does a [`Quad`] matter.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Derivatives {
    /// None.
    None,
    /// Only textures' implicit levels of detail (a caller whose textures
    /// have one level and one filter, where the level changes nothing, may
    /// run it without a quad).
    LevelOfDetail,
    /// `dFdx`, `dFdy` or `fwidth` (and maybe levels of detail).
    Expressions,
}

/// How an invocation ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Its outputs, in the order of [`Interpreter::outputs`].
    Output(Vec<Value>),
    /// The fragment was discarded.
    Discarded,
}

/// A fragment's quad neighbours, for its derivatives: the fragment beside it
/// in its row and the one beside it in its column.
#[derive(Debug, Clone, PartialEq)]
pub struct Quad {
    /// The neighbour in the row (x ± 1).
    pub horizontal: Neighbour,
    /// The neighbour in the column (wgpu's y ± 1, y down).
    pub vertical: Neighbour,
}

/// One quad neighbour: its inputs, and whether it comes after the fragment
/// (x + 1 or y + 1: the derivative is its value minus the fragment's) or
/// before it (the fragment's value minus its).
#[derive(Debug, Clone, PartialEq)]
pub struct Neighbour {
    /// Its inputs, as [`Interpreter::run`] takes them.
    pub inputs: Vec<Value>,
    /// Whether it is at x + 1 (y + 1).
    pub after: bool,
}

/// A derivative site: the function (`None`: the entry point), the
/// expression, and the value there.
pub(crate) type Site = (Option<Handle<naga::Function>>, Handle<Expression>, Value);

/// What derivative sites do in an invocation.
pub(crate) enum Sites {
    /// Give 0 (no quad).
    Ignore,
    /// Record their values and give 0 (a quad neighbour).
    Record(Vec<Site>),
    /// Give the differences with the neighbours' recorded values.
    Replay {
        horizontal: (Vec<Site>, bool),
        vertical: (Vec<Site>, bool),
        /// The next site's index.
        next: usize,
    },
}

/// How a statement ends.
pub(crate) enum Flow {
    Next,
    Break,
    Continue,
    Return(Option<Value>),
    Kill,
}

/// The state of one function call.
pub(crate) struct Frame<'m> {
    pub(crate) function: &'m Function,
    /// The function's handle (`None`: the entry point).
    pub(crate) handle: Option<Handle<Function>>,
    pub(crate) args: Vec<Value>,
    /// Each expression's value, once computed.
    pub(crate) exprs: Vec<Option<Value>>,
    /// Its depth (0: the entry point).
    pub(crate) depth: u32,
}

/// One invocation.
pub(crate) struct Invocation<'a, 'm> {
    pub(crate) interp: &'a Interpreter<'m>,
    pub(crate) textures: &'a dyn Textures,
    private: Vec<Option<Value>>,
    /// The local variables of each frame.
    locals: Vec<Vec<Value>>,
    pub(crate) sites: Sites,
    pub(crate) tracer: Option<&'a mut dyn Tracer>,
    /// The storage buffers a compute stage writes.
    memory: Option<&'a mut Memory>,
}

impl<'m> Interpreter<'m> {
    /// The entry point of `stage` in `module`, with its uniform blocks read
    /// from `buffers`.
    pub fn new(module: &'m Module, stage: ShaderStage, buffers: Buffers<'_>) -> Result<Interpreter<'m>, Error> {
        let entry = module
            .entry_points
            .iter()
            .find(|e| e.stage == stage)
            .ok_or_else(|| Error::binding(format!("the module has no {stage:?} entry point")))?;
        let mut interp = Interpreter {
            module,
            entry,
            constants: Vec::new(),
            shared: Vec::new(),
            private: Vec::new(),
            derivatives: derivatives(module),
        };
        interp.constants = interp.global_expressions();
        for (handle, var) in module.global_variables.iter() {
            let (shared, private) = interp.global(handle, var, buffers)?;
            interp.shared.push(shared);
            interp.private.push(private);
        }
        Ok(interp)
    }

    /// The value of every global expression that can be computed (those
    /// that cannot are an error where they are used).
    fn global_expressions(&self) -> Vec<Option<Value>> {
        let mut values: Vec<Option<Value>> = Vec::with_capacity(self.module.global_expressions.len());
        for (_, expr) in self.module.global_expressions.iter() {
            let value = crate::constant::constant(self.module, expr, &values).ok();
            values.push(value);
        }
        values
    }

    /// A global variable's shared value and private initial value.
    fn global(
        &self,
        handle: Handle<naga::GlobalVariable>,
        var: &naga::GlobalVariable,
        buffers: Buffers<'_>,
    ) -> Result<(Option<Value>, Option<Value>), Error> {
        let types = &self.module.types;
        Ok(match var.space {
            AddressSpace::Private | AddressSpace::Function => {
                let init = match var.init {
                    Some(e) => {
                        self.constants[e.index()].clone().ok_or_else(|| Error::unsupported("this initializer"))?
                    }
                    None => Value::zero(types, var.ty)?,
                };
                (None, Some(init))
            }
            AddressSpace::Uniform | AddressSpace::Storage { .. } if !writable(var) => {
                let binding = var.binding.ok_or_else(|| Error::internal("a buffer without a binding"))?;
                let bytes = buffers.iter().find(|(b, _)| *b == binding).map(|(_, bytes)| *bytes).ok_or_else(|| {
                    let name = var.name.as_deref().unwrap_or("?");
                    Error::binding(format!(
                        "no bytes for buffer `{name}` (group {}, binding {})",
                        binding.group, binding.binding
                    ))
                })?;
                (Some(crate::layout::decode(types, &types[var.ty].inner, bytes, 0)?), None)
            }
            AddressSpace::Handle => (Some(Value::Resource(handle)), None),
            // Writable storage buffers are in the invocation's memory;
            // workgroup variables and the like are an error where used.
            _ => (None, None),
        })
    }

    /// The entry point's inputs, in the order [`Interpreter::run`] takes
    /// them: each binding and its type (a struct argument's members in
    /// order).
    pub fn inputs(&self) -> Vec<(Binding, Handle<naga::Type>)> {
        let mut out = Vec::new();
        for arg in &self.entry.function.arguments {
            self.flatten(arg.binding.as_ref(), arg.ty, &mut out);
        }
        out
    }

    /// The entry point's outputs, in the order of [`Outcome::Output`].
    pub fn outputs(&self) -> Vec<(Binding, Handle<naga::Type>)> {
        let mut out = Vec::new();
        if let Some(result) = &self.entry.function.result {
            self.flatten(result.binding.as_ref(), result.ty, &mut out);
        }
        out
    }

    /// Appends `ty` bound to `binding`, or its members with their bindings.
    fn flatten(&self, binding: Option<&Binding>, ty: Handle<naga::Type>, out: &mut Vec<(Binding, Handle<naga::Type>)>) {
        match (binding, &self.module.types[ty].inner) {
            (Some(b), _) => out.push((b.clone(), ty)),
            (None, TypeInner::Struct { members, .. }) => {
                for m in members {
                    self.flatten(m.binding.as_ref(), m.ty, out);
                }
            }
            (None, _) => {}
        }
    }

    /// Which derivatives the entry point takes ([`derivatives`]).
    pub fn derivatives(&self) -> Derivatives {
        self.derivatives
    }

    /// The module.
    pub fn module(&self) -> &'m Module {
        self.module
    }

    /// Runs one invocation with `inputs` (in the order of
    /// [`Interpreter::inputs`]), sampling `textures`; with `quad`, first its
    /// neighbours, for derivatives (module docs). `tracer` hears of the
    /// invocation's values (not the neighbours').
    pub fn run<'s>(
        &'s self,
        inputs: &[Value],
        textures: &'s dyn Textures,
        quad: Option<&Quad>,
        tracer: Option<&'s mut dyn Tracer>,
    ) -> Result<Outcome, Error> {
        let sites = match quad {
            Some(quad) if self.derivatives != Derivatives::None => {
                let record = |n: &Neighbour| -> Result<(Vec<Site>, bool), Error> {
                    let mut inv = self.invocation(textures, Sites::Record(Vec::new()), None, None);
                    inv.entry(&n.inputs)?;
                    match inv.sites {
                        Sites::Record(sites) => Ok((sites, n.after)),
                        _ => Ok((Vec::new(), n.after)),
                    }
                };
                Sites::Replay { horizontal: record(&quad.horizontal)?, vertical: record(&quad.vertical)?, next: 0 }
            }
            _ => Sites::Ignore,
        };
        self.invocation(textures, sites, tracer, None).entry(inputs)
    }

    /// Runs a compute entry point's invocations `0..count` in order, as
    /// one row of workgroups along x (how the translator's compute stages
    /// are dispatched), reading and writing the storage buffers in
    /// `memory`.
    pub fn dispatch(&self, count: u32, memory: &mut Memory, textures: &dyn Textures) -> Result<(), Error> {
        let size = self.entry.workgroup_size[0].max(1);
        let inputs = self.inputs();
        let uvec3 = |x: u32| Value::Vector(Vector::from_slice(&[Scalar::U32(x), Scalar::U32(0), Scalar::U32(0)]));
        for i in 0..count {
            let values = inputs
                .iter()
                .map(|(binding, _)| match binding {
                    Binding::BuiltIn(naga::BuiltIn::GlobalInvocationId) => Ok(uvec3(i)),
                    Binding::BuiltIn(naga::BuiltIn::LocalInvocationId) => Ok(uvec3(i % size)),
                    Binding::BuiltIn(naga::BuiltIn::LocalInvocationIndex) => Ok(Value::Scalar(Scalar::U32(i % size))),
                    Binding::BuiltIn(naga::BuiltIn::WorkGroupId) => Ok(uvec3(i / size)),
                    Binding::BuiltIn(naga::BuiltIn::NumWorkGroups) => {
                        Ok(Value::Vector(Vector::from_slice(&[count.div_ceil(size), 1, 1].map(Scalar::U32))))
                    }
                    other => Err(Error::unsupported(format!("the compute input {other:?}"))),
                })
                .collect::<Result<Vec<_>, _>>()?;
            self.invocation(textures, Sites::Ignore, None, Some(&mut *memory)).entry(&values)?;
        }
        Ok(())
    }

    fn invocation<'a>(
        &'a self,
        textures: &'a dyn Textures,
        sites: Sites,
        tracer: Option<&'a mut dyn Tracer>,
        memory: Option<&'a mut Memory>,
    ) -> Invocation<'a, 'm> {
        let private = self.private.clone();
        Invocation { interp: self, textures, private, locals: Vec::new(), sites, tracer, memory }
    }
}

/// Which derivatives the functions of `module` take: a `Derivative`
/// expression, or an implicitly levelled texture sample.
pub fn derivatives(module: &Module) -> Derivatives {
    let functions = module.functions.iter().map(|(_, f)| f).chain(module.entry_points.iter().map(|e| &e.function));
    let mut found = Derivatives::None;
    for (_, e) in functions.flat_map(|f| f.expressions.iter()) {
        match e {
            Expression::Derivative { .. } => return Derivatives::Expressions,
            Expression::ImageSample { level: naga::SampleLevel::Auto | naga::SampleLevel::Bias(_), .. } => {
                found = Derivatives::LevelOfDetail;
            }
            _ => {}
        }
    }
    found
}

impl<'a, 'm> Invocation<'a, 'm> {
    /// Runs the entry point on `inputs`.
    fn entry(&mut self, inputs: &[Value]) -> Result<Outcome, Error> {
        let interp = self.interp;
        let function = &interp.entry.function;
        let mut given = inputs.iter();
        let mut args = Vec::with_capacity(function.arguments.len());
        for arg in &function.arguments {
            args.push(self.assemble(arg.binding.as_ref(), arg.ty, &mut given)?);
        }
        if given.next().is_some() {
            return Err(Error::binding("more inputs than the entry point takes"));
        }
        match self.call(function, None, args)? {
            Flow::Kill => Ok(Outcome::Discarded),
            Flow::Return(value) => {
                let mut out = Vec::new();
                if let (Some(result), Some(value)) = (&function.result, value) {
                    self.split(result.binding.as_ref(), result.ty, value, &mut out);
                }
                Ok(Outcome::Output(out))
            }
            _ => Ok(Outcome::Output(Vec::new())),
        }
    }

    /// The argument of type `ty` from the next inputs: one converted to the
    /// type, or a struct of several.
    fn assemble<'v>(
        &self,
        binding: Option<&Binding>,
        ty: Handle<naga::Type>,
        given: &mut impl Iterator<Item = &'v Value>,
    ) -> Result<Value, Error> {
        let types = &self.interp.module.types;
        match (binding, &types[ty].inner) {
            (None, TypeInner::Struct { members, .. }) => {
                let parts = members.iter().map(|m| self.assemble(m.binding.as_ref(), m.ty, given));
                Ok(Value::Composite(parts.collect::<Result<_, _>>()?))
            }
            (_, inner) => {
                let value = given.next().ok_or_else(|| Error::binding("fewer inputs than the entry point takes"))?;
                conform(value, inner)
            }
        }
    }

    /// Appends the parts of `value` that have bindings.
    fn split(&self, binding: Option<&Binding>, ty: Handle<naga::Type>, value: Value, out: &mut Vec<Value>) {
        match (binding, &self.interp.module.types[ty].inner, value) {
            (Some(_), _, value) => out.push(value),
            (None, TypeInner::Struct { members, .. }, Value::Composite(parts)) => {
                for (m, part) in members.iter().zip(parts) {
                    self.split(m.binding.as_ref(), m.ty, part, out);
                }
            }
            _ => {}
        }
    }

    /// Calls `function` with `args` in a new frame.
    pub(crate) fn call(
        &mut self,
        function: &'m Function,
        handle: Option<Handle<Function>>,
        args: Vec<Value>,
    ) -> Result<Flow, Error> {
        let depth = self.locals.len();
        if depth >= MAX_CALL_DEPTH {
            return Err(Error { kind: ErrorKind::TooDeep, span: None });
        }
        let mut frame =
            Frame { function, handle, args, exprs: vec![None; function.expressions.len()], depth: depth as u32 };
        let mut locals = Vec::with_capacity(function.local_variables.len());
        for (handle, local) in function.local_variables.iter() {
            let value = match local.init {
                Some(init) => {
                    let value = self.eval(&mut frame, init)?;
                    // A constant initializer is the variable's first store.
                    if let Some(tracer) = self.tracer.as_deref_mut() {
                        tracer.store(local.name.as_deref(), function.local_variables.get_span(handle), &value);
                    }
                    value
                }
                None => Value::zero(&self.interp.module.types, local.ty)?,
            };
            locals.push(value);
        }
        self.locals.push(locals);
        let flow = self.block(&mut frame, &function.body);
        self.locals.pop();
        flow
    }

    /// Runs the statements of `block` until one leaves it.
    pub(crate) fn block(&mut self, frame: &mut Frame<'m>, block: &'m Block) -> Result<Flow, Error> {
        for (statement, span) in block.span_iter() {
            match self.statement(frame, statement, *span).map_err(|e| e.at(*span))? {
                Flow::Next => {}
                other => return Ok(other),
            }
        }
        Ok(Flow::Next)
    }

    /// Runs one statement.
    fn statement(&mut self, frame: &mut Frame<'m>, statement: &'m Statement, span: Span) -> Result<Flow, Error> {
        match statement {
            Statement::Emit(range) => {
                for h in range.clone() {
                    let value = self.compute(frame, h).map_err(|e| e.at(frame.function.expressions.get_span(h)))?;
                    if let Some(tracer) = self.tracer.as_deref_mut() {
                        let name = frame.function.named_expressions.get(&h).map(String::as_str);
                        let what = Computed::of(&frame.function.expressions[h], name);
                        // The front end may leave expressions without spans: the Emit's, then.
                        let at = frame.function.expressions.get_span(h);
                        tracer.value(frame.handle, &what, if at == Span::UNDEFINED { span } else { at }, &value);
                    }
                    frame.exprs[h.index()] = Some(value);
                }
                Ok(Flow::Next)
            }
            Statement::Block(block) => self.block(frame, block),
            Statement::If { condition, accept, reject } => {
                let taken = self.eval(frame, *condition)?.scalar()?.as_bool();
                if let Some(tracer) = self.tracer.as_deref_mut() {
                    tracer.branch(span, taken);
                }
                self.block(frame, if taken { accept } else { reject })
            }
            Statement::Switch { selector, cases } => self.switch(frame, *selector, cases),
            Statement::Loop { body, continuing, break_if } => self.run_loop(frame, body, continuing, *break_if, span),
            Statement::Break => Ok(Flow::Break),
            Statement::Continue => Ok(Flow::Continue),
            Statement::Return { value } => Ok(Flow::Return(match value {
                Some(v) => Some(self.eval(frame, *v)?),
                None => None,
            })),
            Statement::Kill => Ok(Flow::Kill),
            Statement::ControlBarrier(_) | Statement::MemoryBarrier(_) => Ok(Flow::Next),
            Statement::Store { pointer, value } => {
                let (pointer, value) = (self.eval(frame, *pointer)?, self.eval(frame, *value)?);
                let Value::Pointer(pointer) = pointer else {
                    return Err(Error::internal("a store through a non-pointer"));
                };
                if self.tracer.is_some() {
                    let name = self.interp.root_name(frame, pointer.root).map(|n| self.path_name(n, &pointer));
                    if let Some(tracer) = self.tracer.as_deref_mut() {
                        tracer.store(name.as_deref(), span, &value);
                    }
                }
                self.store(&pointer, value)?;
                Ok(Flow::Next)
            }
            Statement::Call { function, arguments, result } => {
                let args = arguments.iter().map(|a| self.eval(frame, *a)).collect::<Result<Vec<_>, _>>()?;
                let callee = &self.interp.module.functions[*function];
                match self.call(callee, Some(*function), args)? {
                    Flow::Kill => Ok(Flow::Kill),
                    Flow::Return(value) => {
                        if let (Some(result), Some(value)) = (result, value) {
                            if let Some(tracer) = self.tracer.as_deref_mut() {
                                let what = Computed::Call(callee.name.as_deref().unwrap_or("?"));
                                tracer.value(frame.handle, &what, span, &value);
                            }
                            frame.exprs[result.index()] = Some(value);
                        }
                        Ok(Flow::Next)
                    }
                    _ => Ok(Flow::Next),
                }
            }
            other => Err(Error::unsupported(statement_name(other))),
        }
    }

    /// A `switch`: from the case that matches the selector (or the default)
    /// on, through cases that fall through.
    fn switch(
        &mut self,
        frame: &mut Frame<'m>,
        selector: Handle<Expression>,
        cases: &'m [naga::SwitchCase],
    ) -> Result<Flow, Error> {
        let selector = self.eval(frame, selector)?.scalar()?;
        let matches = |value: &naga::SwitchValue| match (value, selector) {
            (naga::SwitchValue::I32(v), Scalar::I32(s)) => *v == s,
            (naga::SwitchValue::U32(v), Scalar::U32(s)) => *v == s,
            _ => false,
        };
        let start = cases
            .iter()
            .position(|c| matches(&c.value))
            .or_else(|| cases.iter().position(|c| c.value == naga::SwitchValue::Default));
        let Some(start) = start else { return Ok(Flow::Next) };
        for case in &cases[start..] {
            match self.block(frame, &case.body)? {
                Flow::Next if case.fall_through => {}
                Flow::Next | Flow::Break => return Ok(Flow::Next),
                other => return Ok(other),
            }
        }
        Ok(Flow::Next)
    }

    /// A loop: the body, then the continuing block and `break if`, until a
    /// `break`, at most [`MAX_ITERATIONS`] times.
    fn run_loop(
        &mut self,
        frame: &mut Frame<'m>,
        body: &'m Block,
        continuing: &'m Block,
        break_if: Option<Handle<Expression>>,
        span: Span,
    ) -> Result<Flow, Error> {
        let mut iterations = 0u64;
        let flow = loop {
            iterations += 1;
            if iterations > MAX_ITERATIONS {
                return Err(Error { kind: ErrorKind::RunawayLoop, span: span.to_range() });
            }
            match self.block(frame, body)? {
                Flow::Break => break Flow::Next,
                Flow::Next | Flow::Continue => {}
                other => break other,
            }
            match self.block(frame, continuing)? {
                Flow::Next | Flow::Continue | Flow::Break => {}
                other => break other,
            }
            if let Some(condition) = break_if
                && self.eval(frame, condition)?.scalar()?.as_bool()
            {
                break Flow::Next;
            }
        };
        if let Some(tracer) = self.tracer.as_deref_mut() {
            tracer.looped(span, iterations);
        }
        Ok(flow)
    }

    /// The value `pointer` points at (only that part cloned).
    pub(crate) fn load(&self, pointer: &Pointer) -> Result<Value, Error> {
        if let Some(var) = self.in_memory(pointer.root) {
            let memory = self.memory.as_deref().ok_or_else(|| self.interp.unsupported_global(var))?;
            return memory.load(self.interp.module, &self.interp.module.global_variables[var], &pointer.path);
        }
        let mut value = self.root(pointer.root)?;
        let steps = pointer.path.steps();
        for (i, &step) in steps.iter().enumerate() {
            match value {
                Value::Composite(parts) if !parts.is_empty() => value = &parts[(step as usize).min(parts.len() - 1)],
                Value::Vector(_) if i + 1 == steps.len() => return value.part(u64::from(step)),
                _ => return Err(Error::internal("a pointer path past its value")),
            }
        }
        Ok(value.clone())
    }

    /// The variable at `root`.
    fn root(&self, root: Root) -> Result<&Value, Error> {
        match root {
            Root::Local { frame, variable } => {
                self.locals[frame as usize].get(variable.index()).ok_or_else(|| Error::internal("a local out of range"))
            }
            Root::Global(h) => self.private[h.index()]
                .as_ref()
                .or(self.interp.shared[h.index()].as_ref())
                .ok_or_else(|| self.interp.unsupported_global(h)),
        }
    }

    /// `name` with `pointer`'s path: `.x`…`.w` for a vector's component,
    /// `[i]` for a part of anything else (`n.z`, `uLights[2][0]`).
    fn path_name(&self, name: &str, pointer: &Pointer) -> String {
        let mut out = name.to_string();
        let Ok(mut value) = self.root(pointer.root) else { return out };
        for &step in pointer.path.steps() {
            match value {
                Value::Vector(_) => out.push(['x', 'y', 'z', 'w'][(step as usize).min(3)]),
                Value::Composite(parts) if !parts.is_empty() => {
                    out.push_str(&format!("[{step}]"));
                    value = &parts[(step as usize).min(parts.len() - 1)];
                    continue;
                }
                _ => {}
            }
            if matches!(value, Value::Vector(_)) {
                out.insert(out.len() - 1, '.');
            }
        }
        out
    }

    /// The writable storage buffer `root` is, if it is one.
    fn in_memory(&self, root: Root) -> Option<Handle<naga::GlobalVariable>> {
        match root {
            Root::Global(h) if writable(&self.interp.module.global_variables[h]) => Some(h),
            _ => None,
        }
    }

    /// Writes `value` where `pointer` points.
    fn store(&mut self, pointer: &Pointer, value: Value) -> Result<(), Error> {
        if let Some(var) = self.in_memory(pointer.root) {
            let module = self.interp.module;
            let memory = self.memory.as_deref_mut().ok_or_else(|| self.interp.unsupported_global(var))?;
            return memory.store(module, &module.global_variables[var], &pointer.path, &value);
        }
        let mut place: &mut Value = match pointer.root {
            Root::Local { frame, variable } => &mut self.locals[frame as usize][variable.index()],
            Root::Global(h) => match &mut self.private[h.index()] {
                Some(v) => v,
                None => return Err(self.interp.unsupported_global(h)),
            },
        };
        let steps = pointer.path.steps();
        for (i, &step) in steps.iter().enumerate() {
            match place.part_mut(step)? {
                PartMut::Value(v) => place = v,
                PartMut::Component(c) if i + 1 == steps.len() => {
                    *c = value.scalar()?;
                    return Ok(());
                }
                PartMut::Component(_) => return Err(Error::internal("a path past a vector component")),
            }
        }
        *place = value;
        Ok(())
    }
}

impl Interpreter<'_> {
    /// The error for a global variable the interpreter holds no value of.
    fn unsupported_global(&self, h: Handle<naga::GlobalVariable>) -> Error {
        let var = &self.module.global_variables[h];
        Error::unsupported(format!(
            "variables in the {:?} address space (`{}`)",
            var.space,
            var.name.as_deref().unwrap_or("?")
        ))
    }

    /// The source name of a pointer's variable.
    fn root_name<'f>(&'f self, frame: &Frame<'f>, root: Root) -> Option<&'f str> {
        match root {
            Root::Local { variable, frame: depth } if depth == frame.depth => {
                frame.function.local_variables[variable].name.as_deref()
            }
            Root::Local { .. } => None,
            Root::Global(h) => self.module.global_variables[h].name.as_deref(),
        }
    }
}

/// `value` as an input of type `inner`: components converted to its scalar
/// type, a vector given fewer components completed as OpenGL completes
/// attributes (0, 0, 0, 1) and one given more cut.
fn conform(value: &Value, inner: &TypeInner) -> Result<Value, Error> {
    let complete = |given: &[Scalar], n: usize, scalar: naga::Scalar| -> Result<Vec<Scalar>, Error> {
        let zero = Scalar::zero(scalar)?;
        Ok((0..n)
            .map(|i| match given.get(i) {
                Some(s) => s.convert(zero),
                None if i == 3 => Scalar::F32(1.0).convert(zero),
                None => zero,
            })
            .collect())
    };
    Ok(match *inner {
        TypeInner::Scalar(scalar) => Value::Scalar(complete(value.components()?, 1, scalar)?[0]),
        TypeInner::Vector { size, scalar } => {
            Value::Vector(Vector::from_slice(&complete(value.components()?, size as usize, scalar)?))
        }
        _ => value.clone(),
    })
}

/// A statement's name, for errors.
fn statement_name(statement: &Statement) -> String {
    format!("the `{}` statement", crate::variant_name(statement))
}
