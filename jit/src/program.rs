//! Tapes to native functions: one Cranelift function per tape, straight-line code in one
//! block, as the generator's Rust is.

use std::collections::HashMap;
use std::time::{Duration, Instant};

use cranelift_codegen::ir::condcodes::FloatCC;
use cranelift_codegen::ir::{
    AbiParam, InstBuilder, MemFlags, StackSlot, StackSlotData, StackSlotKind, Type, Value, types,
};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{FuncId, Linkage, Module, default_libcall_names};
use graspc_codegen::expr::{Operand, Tape, TapeOp};

use crate::JitError;

/// The lengths of a function's input or output segments: an input variable's index
/// runs through them in order (the tape's `vars` = segment 0, then segment 1, …), and
/// each segment is passed as its own pointer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Segments(pub Vec<usize>);

impl Segments {
    fn total(&self) -> usize {
        self.0.iter().sum()
    }

    /// Segment and index of the flat position `k`.
    fn locate(&self, mut k: usize) -> (usize, usize) {
        for (s, &len) in self.0.iter().enumerate() {
            if k < len {
                return (s, k);
            }
            k -= len;
        }
        unreachable!("position checked against the total")
    }
}

/// One function to compile: `tape`'s variables read from the `inputs` segments, its
/// output k written to `outputs` segment `dest[k].0` at index `dest[k].1`; nothing else
/// is written.
#[derive(Debug, Clone, Copy)]
pub struct Function<'a> {
    /// The function's name (for errors).
    pub name: &'a str,
    /// The straight-line program.
    pub tape: &'a Tape,
    /// The input segments (their lengths sum to the tape's variable count).
    pub inputs: &'a Segments,
    /// The output segments.
    pub outputs: &'a Segments,
    /// Where each output goes: (segment, index).
    pub dest: &'a [(usize, usize)],
}

/// A compiled function: 1 when every sine's argument was inside the inline range, 0
/// when one was not (the outputs are then written by [`Program::call`]'s tape).
type Entry = unsafe extern "C" fn(*const *const f64, *const *mut f64) -> i8;

struct Compiled {
    entry: Entry,
    inputs: Segments,
    outputs: Segments,
    /// The tape and destinations, for the calls whose sine arguments are outside the
    /// inline range (|x| ≥ 10⁵ or NaN; never at a grasp's angles): evaluated as the
    /// interpreter does.
    tape: Tape,
    dest: Vec<(usize, usize)>,
}

/// Native functions compiled from tapes, in one executable mapping that lives as long
/// as the value.
pub struct Program {
    module: Option<JITModule>,
    functions: Vec<Compiled>,
    /// Every function's constants, read from memory by the code (their addresses are
    /// in it: a boxed slice's storage does not move).
    _constants: Vec<Box<[f64]>>,
    compile_time: Duration,
}

// SAFETY: after `finalize_definitions` the module is never touched again except to free
// its memory on drop (which needs `&mut self`, so no call can be running); the compiled
// functions read only their arguments and their constant tables, which are immutable.
unsafe impl Send for Program {}
// SAFETY: as above; `call` shares only immutable, finalized code.
unsafe impl Sync for Program {}

impl std::fmt::Debug for Program {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Program")
            .field("functions", &self.functions.len())
            .field("compile_time", &self.compile_time)
            .finish()
    }
}

impl Drop for Program {
    fn drop(&mut self) {
        if let Some(m) = self.module.take() {
            // SAFETY: the functions' pointers die with `self`; no call can outlive it
            unsafe { m.free_memory() };
        }
    }
}

impl Program {
    /// Compile `functions` for this host (FMA where the CPU has it, as the generated
    /// code's run-time choice).
    pub fn compile(functions: &[Function<'_>]) -> Result<Program, JitError> {
        Self::compile_with(functions, graspc_runtime::math::fused_available())
    }

    /// [`Program::compile`] with the fused multiply-add chosen: `fused` contracts
    /// every sum of a single-use product into one `fma`.
    pub fn compile_with(functions: &[Function<'_>], fused: bool) -> Result<Program, JitError> {
        let started = Instant::now();
        for f in functions {
            check_layout(f)?;
        }
        let host = |reason: String| JitError::UnsupportedHost { reason };
        let mut flags = settings::builder();
        for (k, v) in [("opt_level", "speed"), ("is_pic", "false")] {
            flags.set(k, v).map_err(|e| host(e.to_string()))?;
        }
        let isa = cranelift_native::builder()
            .map_err(|e| host(e.to_string()))?
            .finish(settings::Flags::new(flags))
            .map_err(|e| host(e.to_string()))?;
        let jb = JITBuilder::with_isa(isa, default_libcall_names());
        let mut module = JITModule::new(jb);
        let ptr = module.target_config().pointer_type();
        let compile_err = |name: &str, e: String| JitError::Compile {
            function: name.to_string(),
            reason: e,
        };

        let mut ctx = module.make_context();
        let mut fbc = FunctionBuilderContext::new();
        let mut ids: Vec<FuncId> = Vec::new();
        let mut tables = Vec::new();
        for (k, f) in functions.iter().enumerate() {
            ctx.func.signature.params.push(AbiParam::new(ptr));
            ctx.func.signature.params.push(AbiParam::new(ptr));
            ctx.func.signature.returns.push(AbiParam::new(types::I8));
            let table = constants(f.tape);
            {
                let b = FunctionBuilder::new(&mut ctx.func, &mut fbc);
                Emitter::new(b, f, ptr, fused, &table).emit();
            }
            tables.push(table);
            let id = module
                .declare_function(&format!("f{k}"), Linkage::Local, &ctx.func.signature)
                .map_err(|e| compile_err(f.name, format!("{e:?}")))?;
            module
                .define_function(id, &mut ctx)
                .map_err(|e| compile_err(f.name, format!("{e:?}")))?;
            module.clear_context(&mut ctx);
            ids.push(id);
        }
        module
            .finalize_definitions()
            .map_err(|e| compile_err("(module)", format!("{e:?}")))?;
        let compiled = functions
            .iter()
            .zip(&ids)
            .map(|(f, &id)| {
                let code = module.get_finalized_function(id);
                // SAFETY: the function was declared with this signature (two pointers,
                // an i8 result) in the host's default calling convention
                let entry = unsafe { std::mem::transmute::<*const u8, Entry>(code) };
                Compiled {
                    entry,
                    inputs: f.inputs.clone(),
                    outputs: f.outputs.clone(),
                    tape: f.tape.clone(),
                    dest: f.dest.to_vec(),
                }
            })
            .collect();
        Ok(Program {
            module: Some(module),
            _constants: tables,
            functions: compiled,
            compile_time: started.elapsed(),
        })
    }

    /// The wall time [`Program::compile`] took.
    pub fn compile_time(&self) -> Duration {
        self.compile_time
    }

    /// Run function `k` on `inputs` into `outputs`, one slice per segment. Panics if a
    /// slice is shorter than its segment or the counts differ (a caller bug: the
    /// lengths are the model's sizes, never user input).
    #[inline]
    pub fn call<const I: usize, const O: usize>(
        &self,
        k: usize,
        inputs: [&[f64]; I],
        outputs: [&mut [f64]; O],
    ) {
        let f = &self.functions[k];
        assert_eq!(f.inputs.0.len(), I, "input segment count");
        assert_eq!(f.outputs.0.len(), O, "output segment count");
        let mut ins = [std::ptr::null::<f64>(); I];
        for ((p, s), &len) in ins.iter_mut().zip(&inputs).zip(&f.inputs.0) {
            assert!(s.len() >= len, "input segment length");
            *p = s.as_ptr();
        }
        let mut outputs = outputs;
        let mut outs = [std::ptr::null_mut::<f64>(); O];
        for ((p, s), &len) in outs.iter_mut().zip(outputs.iter_mut()).zip(&f.outputs.0) {
            assert!(s.len() >= len, "output segment length");
            *p = s.as_mut_ptr();
        }
        // SAFETY: every segment is at least as long as the function reads or writes
        // (checked above), and the code is alive while `self` is
        let inline = unsafe { (f.entry)(ins.as_ptr(), outs.as_ptr()) };
        if inline == 0 {
            // a sine's argument outside the inline range: the tape, as the interpreter
            let vars: Vec<f64> = inputs
                .iter()
                .zip(&f.inputs.0)
                .flat_map(|(s, &len)| s[..len].iter().copied())
                .collect();
            let mut values = vec![0.0; f.tape.n_outputs()];
            f.tape.eval(&vars, &mut Vec::new(), &mut values);
            for (&(seg, i), v) in f.dest.iter().zip(values) {
                outputs[seg][i] = v;
            }
        }
    }
}

fn check_layout(f: &Function<'_>) -> Result<(), JitError> {
    let bad = |reason: String| JitError::Layout {
        function: f.name.to_string(),
        reason,
    };
    if f.inputs.total() != f.tape.n_vars() {
        return Err(bad(format!(
            "{} input values for a tape of {} variables",
            f.inputs.total(),
            f.tape.n_vars()
        )));
    }
    if f.dest.len() != f.tape.n_outputs() {
        return Err(bad(format!(
            "{} destinations for {} outputs",
            f.dest.len(),
            f.tape.n_outputs()
        )));
    }
    for &(s, i) in f.dest {
        if f.outputs.0.get(s).is_none_or(|&len| i >= len) {
            return Err(bad(format!("destination ({s}, {i}) outside the outputs")));
        }
    }
    // offsets are i32 bytes
    if f.inputs
        .0
        .iter()
        .chain(&f.outputs.0)
        .any(|&n| n > (i32::MAX / 8) as usize)
    {
        return Err(bad("a segment too long for 32-bit offsets".into()));
    }
    Ok(())
}

/// One tape into one function body.
struct Emitter<'a, 'b> {
    b: FunctionBuilder<'b>,
    f: &'a Function<'a>,
    ptr: Type,
    fused: bool,
    in_base: Vec<Option<Value>>,
    out_base: Vec<Option<Value>>,
    slots: Vec<Option<Value>>,
    /// Output indices per slot.
    stores: Vec<Vec<usize>>,
    /// The constants' table and each constant's index in it (by its bits).
    table: &'a [f64],
    table_index: HashMap<u64, usize>,
    table_base: Option<Value>,
    /// The position being emitted, and each slot's (in the inline copy's order).
    pos: usize,
    def_pos: Vec<usize>,
    /// Per slot: its place in `spill_slot` when it is used far from where it is
    /// computed ([`Emitter::plan_spills`]).
    spill: Vec<Option<i32>>,
    spill_slot: Option<StackSlot>,
}

impl<'a, 'b> Emitter<'a, 'b> {
    fn new(
        b: FunctionBuilder<'b>,
        f: &'a Function<'a>,
        ptr: Type,
        fused: bool,
        table: &'a [f64],
    ) -> Self {
        let n_ops = f.tape.ops().len();
        let mut stores = vec![Vec::new(); n_ops];
        for (k, o) in f.tape.outputs().iter().enumerate() {
            if let Operand::Slot(s) = *o {
                stores[s].push(k);
            }
        }
        Emitter {
            b,
            f,
            ptr,
            fused,
            in_base: vec![None; f.inputs.0.len()],
            out_base: vec![None; f.outputs.0.len()],
            slots: vec![None; n_ops],
            stores,
            table,
            table_index: table
                .iter()
                .enumerate()
                .map(|(k, c)| (c.to_bits(), k))
                .collect(),
            table_base: None,
            pos: 0,
            def_pos: vec![0; n_ops],
            spill: vec![None; n_ops],
            spill_slot: None,
        }
    }

    /// A constant, loaded from the function's table where it is used (a load the
    /// instruction selector folds into its user, as the Rust compiler's constant pool;
    /// an immediate would be one register, live across the whole function).
    fn constant(&mut self, c: f64) -> Value {
        let k = self.table_index[&c.to_bits()];
        let base = match self.table_base {
            Some(v) => v,
            None => {
                let addr = self.table.as_ptr() as i64;
                let v = self.b.ins().iconst(self.ptr, addr);
                self.table_base = Some(v);
                v
            }
        };
        self.b
            .ins()
            .load(types::F64, MemFlags::trusted(), base, (k * 8) as i32)
    }

    fn base(&mut self, output: bool, s: usize) -> Value {
        let cache = if output {
            &mut self.out_base
        } else {
            &mut self.in_base
        };
        if let Some(v) = cache[s] {
            return v;
        }
        let table = self
            .b
            .block_params(self.b.current_block().expect("in the block"))[usize::from(output)];
        let v = self
            .b
            .ins()
            .load(self.ptr, MemFlags::trusted(), table, (s * 8) as i32);
        let cache = if output {
            &mut self.out_base
        } else {
            &mut self.in_base
        };
        cache[s] = Some(v);
        v
    }

    fn operand(&mut self, o: Operand) -> Value {
        match o {
            Operand::Const(c) => self.constant(c),
            Operand::Var(i) => {
                // loaded at every use (folded into its user), not kept in a register
                let (s, k) = self.f.inputs.locate(i);
                let base = self.base(false, s);
                self.b
                    .ins()
                    .load(types::F64, MemFlags::trusted(), base, (k * 8) as i32)
            }
            Operand::Slot(s) => match (self.spill[s], self.spill_slot) {
                (Some(off), Some(ss)) if self.pos - self.def_pos[s] > NEAR => {
                    self.b.ins().stack_load(types::F64, ss, off)
                }
                _ => self.slots[s].expect("operands come before their uses"),
            },
        }
    }

    fn store(&mut self, output: usize, v: Value) {
        let (s, k) = self.f.dest[output];
        let base = self.base(true, s);
        self.b
            .ins()
            .store(MemFlags::trusted(), v, base, (k * 8) as i32);
    }

    fn set(&mut self, slot: usize, v: Value) {
        self.slots[slot] = Some(v);
        self.def_pos[slot] = self.pos;
        for k in std::mem::take(&mut self.stores[slot]) {
            self.store(k, v);
        }
        if let (Some(off), Some(ss)) = (self.spill[slot], self.spill_slot) {
            self.b.ins().stack_store(v, ss, off);
        }
    }

    /// Which values to keep in memory: those used more than [`NEAR`] positions after
    /// they are computed are stored to the stack once, and read back where used that
    /// far away (a load the instruction selector folds into its user). The register
    /// allocator would spill them anyway, and its reloads are instructions of their own:
    /// this is how the Rust compiler's code keeps the generator's long-lived values.
    /// `sequence`: the operations in emission order, `None` for the batch of sines and
    /// cosines (its arguments `batch` used there).
    fn plan_spills(
        &mut self,
        ops: &[TapeOp],
        sequence: &[Option<usize>],
        batch: &[Operand],
        deferred: &[bool],
        fma: &[Option<(usize, Operand)>],
    ) {
        let n = ops.len();
        let mut def = vec![0usize; n];
        let mut last = vec![0usize; n];
        let batched: std::collections::HashSet<OperandKey> =
            batch.iter().map(|&a| key(a)).collect();
        let note = |o: Operand, p: usize, last: &mut Vec<usize>| {
            if let Operand::Slot(s) = o {
                last[s] = last[s].max(p);
            }
        };
        let own = |op: &TapeOp| -> [Option<Operand>; 2] {
            match *op {
                TapeOp::Add(a, b) | TapeOp::Mul(a, b) => [Some(a), Some(b)],
                TapeOp::Neg(a) | TapeOp::Sin(a) | TapeOp::Cos(a) => [Some(a), None],
            }
        };
        for (p, step) in sequence.iter().enumerate() {
            let Some(k) = *step else {
                for &a in batch {
                    note(a, p, &mut last);
                }
                continue;
            };
            if deferred[k] {
                continue;
            }
            def[k] = p;
            match (ops[k], fma[k]) {
                (TapeOp::Sin(a) | TapeOp::Cos(a), _) => {
                    if !batched.contains(&key(a)) {
                        note(a, p, &mut last);
                    }
                }
                (_, Some((t, c))) => {
                    for o in own(&ops[t]).into_iter().flatten().chain([c]) {
                        note(o, p, &mut last);
                    }
                }
                (op, None) => {
                    for o in own(&op).into_iter().flatten() {
                        note(o, p, &mut last);
                    }
                }
            }
        }
        let mut count = 0i32;
        for k in 0..n {
            if !deferred[k] && last[k] > def[k] + NEAR {
                self.spill[k] = Some(count * 8);
                count += 1;
            }
        }
        if count > 0 {
            self.spill_slot = Some(self.b.create_sized_stack_slot(StackSlotData::new(
                StackSlotKind::ExplicitSlot,
                (count as u32) * 8,
                3,
            )));
        }
    }

    fn emit(mut self) {
        let block = self.b.create_block();
        self.b.append_block_params_for_function_params(block);
        self.b.switch_to_block(block);
        self.b.seal_block(block);

        let tape = self.f.tape;
        let ops = tape.ops();
        // outputs that are constants or variables
        for (k, &o) in tape.outputs().iter().enumerate() {
            if !matches!(o, Operand::Slot(_)) {
                let v = self.operand(o);
                self.store(k, v);
            }
        }

        // uses of every slot (outputs included)
        let mut uses = vec![0usize; ops.len()];
        let slot_of = |o: Operand| match o {
            Operand::Slot(s) => Some(s),
            _ => None,
        };
        let operands = |op: &TapeOp| -> [Option<Operand>; 2] {
            match *op {
                TapeOp::Add(a, b) | TapeOp::Mul(a, b) => [Some(a), Some(b)],
                TapeOp::Neg(a) | TapeOp::Sin(a) | TapeOp::Cos(a) => [Some(a), None],
            }
        };
        for op in ops {
            for s in operands(op).into_iter().flatten().filter_map(slot_of) {
                uses[s] += 1;
            }
        }
        for s in tape.outputs().iter().copied().filter_map(slot_of) {
            uses[s] += 1;
        }

        // a single-use product feeding a sum is taken by that sum's fused multiply-add
        // (`fma[k]`: the operation taken and the sum's other operand)
        let mut deferred = vec![false; ops.len()];
        let mut fma: Vec<Option<(usize, Operand)>> = vec![None; ops.len()];
        if self.fused {
            for (k, op) in ops.iter().enumerate() {
                if let TapeOp::Add(a, b) = *op {
                    let product = |o: Operand| {
                        slot_of(o).filter(|&s| {
                            uses[s] == 1 && matches!(ops[s], TapeOp::Mul(..)) && !deferred[s]
                        })
                    };
                    if let Some(s) = product(a) {
                        deferred[s] = true;
                        fma[k] = Some((s, b));
                    } else if let Some(s) = product(b) {
                        deferred[s] = true;
                        fma[k] = Some((s, a));
                    }
                }
            }
        }
        // a single-use negation added is subtracted instead (a − b, as the Rust
        // compiler folds `a + -b`; a negation costs a sign mask of its own)
        for (k, op) in ops.iter().enumerate() {
            if let (TapeOp::Add(a, b), None) = (*op, fma[k]) {
                let negated = |o: Operand| {
                    slot_of(o).filter(|&s| {
                        uses[s] == 1 && matches!(ops[s], TapeOp::Neg(..)) && !deferred[s]
                    })
                };
                if let Some(s) = negated(b) {
                    deferred[s] = true;
                    fma[k] = Some((s, a));
                } else if let Some(s) = negated(a) {
                    deferred[s] = true;
                    fma[k] = Some((s, b));
                }
            }
        }

        self.in_order(ops, &deferred, &fma);
        self.b.finalize();
    }

    /// The tape in the generator's order, sines and cosines inline (each argument once);
    /// returns 1, or 0 when an argument was outside the inline range.
    fn in_order(&mut self, ops: &[TapeOp], deferred: &[bool], fma: &[Option<(usize, Operand)>]) {
        let mut pairs: HashMap<OperandKey, (Value, Value)> = HashMap::new();
        let mut in_range: Option<Value> = None;
        let mut placed = vec![false; ops.len()];
        let mut all = |ok: Value, this: &mut Self| {
            in_range = Some(match in_range {
                Some(acc) => this.b.ins().band(acc, ok),
                None => ok,
            });
        };
        // the sines and cosines whose arguments need none: first (each argument's
        // operations before them), two arguments per vector, as the generator's one
        // batch at the top
        let batch = first_level_arguments(ops, self.f.tape.outputs());
        let before = post_order(ops, &batch, &mut placed);
        let main = post_order(ops, self.f.tape.outputs(), &mut placed);
        let sequence: Vec<Option<usize>> = before
            .iter()
            .map(|&k| Some(k))
            .chain([None])
            .chain(main.iter().map(|&k| Some(k)))
            .collect();
        self.plan_spills(ops, &sequence, &batch, deferred, fma);
        for (p, &k) in before.iter().enumerate() {
            self.pos = p;
            if !deferred[k] {
                let v = self.arith(ops, k, fma[k]);
                self.set(k, v);
            }
        }
        self.pos = before.len();
        for pair in batch.chunks(2) {
            let x0 = self.operand(pair[0]);
            let x1 = match pair.get(1) {
                Some(&a) => self.operand(a),
                None => x0,
            };
            let x = self.b.ins().scalar_to_vector(types::F64X2, x0);
            let x = self.b.ins().insertlane(x, x1, 1);
            let (s, c, ok) = self.sin_cos(x, types::F64X2);
            let ok = self.b.ins().vall_true(ok);
            all(ok, self);
            for (lane, &a) in pair.iter().enumerate() {
                let sl = self.b.ins().extractlane(s, lane as u8);
                let cl = self.b.ins().extractlane(c, lane as u8);
                pairs.insert(key(a), (sl, cl));
            }
        }
        for (i, &k) in main.iter().enumerate() {
            self.pos = before.len() + 1 + i;
            let op = &ops[k];
            let v = match *op {
                TapeOp::Sin(a) | TapeOp::Cos(a) => {
                    let (s, c) = match pairs.get(&key(a)) {
                        Some(&p) => p,
                        None => {
                            let x = self.operand(a);
                            let (s, c, ok) = self.sin_cos(x, types::F64);
                            all(ok, self);
                            pairs.insert(key(a), (s, c));
                            (s, c)
                        }
                    };
                    if matches!(op, TapeOp::Sin(_)) { s } else { c }
                }
                _ if deferred[k] => continue,
                _ => self.arith(ops, k, fma[k]),
            };
            self.set(k, v);
        }
        let ok = match in_range {
            Some(ok) => ok,
            None => self.b.ins().iconst(types::I8, 1),
        };
        self.b.ins().return_(&[ok]);
    }

    /// Operation `k`, not a sine or cosine (with `fma` = the product or negation it
    /// takes, and its other operand).
    fn arith(&mut self, ops: &[TapeOp], k: usize, fma: Option<(usize, Operand)>) -> Value {
        match (ops[k], fma) {
            (TapeOp::Add(..), Some((s, c))) => match ops[s] {
                TapeOp::Mul(x, y) => {
                    let (x, y, c) = (self.operand(x), self.operand(y), self.operand(c));
                    self.b.ins().fma(x, y, c)
                }
                TapeOp::Neg(y) => {
                    let (c, y) = (self.operand(c), self.operand(y));
                    self.b.ins().fsub(c, y)
                }
                _ => unreachable!("a sum takes a product or a negation"),
            },
            (TapeOp::Add(a, b), None) => {
                let (a, b) = (self.operand(a), self.operand(b));
                self.b.ins().fadd(a, b)
            }
            (TapeOp::Mul(a, b), _) => {
                let (a, b) = (self.operand(a), self.operand(b));
                self.b.ins().fmul(a, b)
            }
            (TapeOp::Neg(a), _) => {
                // −a = a · (−1) exactly (a NaN's sign aside): the constant's load folds
                // into the multiply, where a sign mask is a register of its own
                let a = self.operand(a);
                let m = self.constant(-1.0);
                self.b.ins().fmul(a, m)
            }
            (TapeOp::Sin(_) | TapeOp::Cos(_), _) => unreachable!("taken by the caller"),
        }
    }

    /// (sin x, cos x, |x| < 10⁵): one lane of [`graspc_runtime::math::sin_cos_n`], the
    /// same IEEE operations in the same order (Cody–Waite reduction, fdlibm's kernels,
    /// the quadrant by bit operations), so bit for bit its values in range.
    fn sin_cos(&mut self, x: Value, ty: Type) -> (Value, Value, Value) {
        let ity = if ty == types::F64 {
            types::I64
        } else {
            types::I64X2
        };
        use graspc_runtime::math as m;
        // a vector bitcast names its lane order
        let lanes = MemFlags::new().with_endianness(cranelift_codegen::ir::Endianness::Little);
        // each constant loaded where it is used (not all first: they would spill)
        let big = self.mul_k(ty, x, m::INV_PIO2);
        let big = self.add_k(ty, big, m::TO_INT);
        let to_int = self.splat(ty, m::TO_INT);
        let f_n = self.b.ins().fsub(big, to_int);
        let n = self.b.ins().bitcast(ity, lanes, big);
        let t = self.mul_k(ty, f_n, m::PIO2_1);
        let t = self.b.ins().fsub(x, t);
        let w = self.mul_k(ty, f_n, m::PIO2_2);
        let r2 = self.b.ins().fsub(t, w);
        let c2 = self.b.ins().fsub(t, r2);
        let c2 = self.b.ins().fsub(c2, w);
        let w = self.mul_k(ty, f_n, m::PIO2_3);
        let r = self.b.ins().fsub(r2, w);
        let c3 = self.b.ins().fsub(r2, r);
        let c3 = self.b.ins().fsub(c3, w);
        let w = self.mul_k(ty, f_n, m::PIO2_3T);
        let c32 = self.b.ins().fadd(c3, c2);
        let w = self.b.ins().fsub(w, c32);
        let y0 = self.b.ins().fsub(r, w);
        let y1 = self.b.ins().fsub(r, y0);
        let y1 = self.b.ins().fsub(y1, w);
        let z = self.b.ins().fmul(y0, y0);
        let w = self.b.ins().fmul(z, z);
        // k_sin(y0, y1) = y0 − ((z (½ y1 − v r) − y1) − v S1), v = z y0,
        // r = S2 + z (S3 + z S4) + z w (S5 + z S6)
        let a = self.mul_k(ty, z, m::S4);
        let a = self.add_k(ty, a, m::S3);
        let a = self.b.ins().fmul(z, a);
        let a = self.add_k(ty, a, m::S2);
        let zw = self.b.ins().fmul(z, w);
        let c = self.mul_k(ty, z, m::S6);
        let c = self.add_k(ty, c, m::S5);
        let c = self.b.ins().fmul(zw, c);
        let rs = self.b.ins().fadd(a, c);
        let v = self.b.ins().fmul(z, y0);
        let hy = self.mul_k(ty, y1, 0.5);
        let vr = self.b.ins().fmul(v, rs);
        let q = self.b.ins().fsub(hy, vr);
        let q = self.b.ins().fmul(z, q);
        let q = self.b.ins().fsub(q, y1);
        let vs1 = self.mul_k(ty, v, m::S1);
        let q = self.b.ins().fsub(q, vs1);
        let sk = self.b.ins().fsub(y0, q);
        // k_cos(y0, y1) = wc + (((1 − wc) − hz) + (z r − y0 y1)), hz = ½ z, wc = 1 − hz,
        // r = z (C1 + z (C2 + z C3)) + w² (C4 + z (C5 + z C6))
        let a = self.mul_k(ty, z, m::C3);
        let a = self.add_k(ty, a, m::C2);
        let a = self.b.ins().fmul(z, a);
        let a = self.add_k(ty, a, m::C1);
        let a = self.b.ins().fmul(z, a);
        let ww = self.b.ins().fmul(w, w);
        let c = self.mul_k(ty, z, m::C6);
        let c = self.add_k(ty, c, m::C5);
        let c = self.b.ins().fmul(z, c);
        let c = self.add_k(ty, c, m::C4);
        let c = self.b.ins().fmul(ww, c);
        let rc = self.b.ins().fadd(a, c);
        let hz = self.mul_k(ty, z, 0.5);
        let one = self.splat(ty, 1.0);
        let wc = self.b.ins().fsub(one, hz);
        let one = self.splat(ty, 1.0);
        let e = self.b.ins().fsub(one, wc);
        let e = self.b.ins().fsub(e, hz);
        let zr = self.b.ins().fmul(z, rc);
        let xy = self.b.ins().fmul(y0, y1);
        let d = self.b.ins().fsub(zr, xy);
        let e = self.b.ins().fadd(e, d);
        let ck = self.b.ins().fadd(wc, e);
        // the quadrant n mod 4 chooses and signs them (bit operations, no branch)
        let one_i = self.splat_int(ity, 1);
        let two_i = self.splat_int(ity, 2);
        let zero = self.splat_int(ity, 0);
        let b = &mut self.b;
        let bit = b.ins().band(n, one_i);
        let swap = b.ins().isub(zero, bit);
        let sb = b.ins().bitcast(ity, lanes, sk);
        let cb = b.ins().bitcast(ity, lanes, ck);
        let keep = b.ins().bnot(swap);
        let so = b.ins().band(sb, keep);
        let cs = b.ins().band(cb, swap);
        let so = b.ins().bor(so, cs);
        let co = b.ins().band(cb, keep);
        let ss = b.ins().band(sb, swap);
        let co = b.ins().bor(co, ss);
        let ns = b.ins().band(n, two_i);
        let ns = b.ins().ishl_imm(ns, 62);
        let so = b.ins().bxor(so, ns);
        let n1 = b.ins().iadd(n, one_i);
        let nc = b.ins().band(n1, two_i);
        let nc = b.ins().ishl_imm(nc, 62);
        let co = b.ins().bxor(co, nc);
        let s = b.ins().bitcast(ty, lanes, so);
        let c = b.ins().bitcast(ty, lanes, co);
        let ax = self.b.ins().fabs(x);
        let lim = self.splat(ty, 1.0e5);
        let ok = self.b.ins().fcmp(FloatCC::LessThan, ax, lim);
        (s, c, ok)
    }

    /// The constant k in every lane of `ty` (F64 or F64X2), loaded from the table.
    fn splat(&mut self, ty: Type, k: f64) -> Value {
        let v = self.constant(k);
        if ty == types::F64 {
            v
        } else {
            self.b.ins().splat(ty, v)
        }
    }

    /// The integer k in every lane of `ty` (I64 or I64X2).
    fn splat_int(&mut self, ty: Type, k: i64) -> Value {
        let v = self.b.ins().iconst(types::I64, k);
        if ty == types::I64 {
            v
        } else {
            self.b.ins().splat(ty, v)
        }
    }

    /// a · k, k a constant (IEEE products and sums are commutative: k · a is the same).
    fn mul_k(&mut self, ty: Type, a: Value, k: f64) -> Value {
        let k = self.splat(ty, k);
        self.b.ins().fmul(a, k)
    }

    /// a + k, k a constant (k + a alike).
    fn add_k(&mut self, ty: Type, a: Value, k: f64) -> Value {
        let k = self.splat(ty, k);
        self.b.ins().fadd(a, k)
    }
}

/// How far (in operations of the emission order) a value may be used from where it is
/// computed and still be read from its register ([`Emitter::plan_spills`]).
const NEAR: usize = 24;

/// The constants of the inline sine and cosine ([`Emitter::sin_cos`]), in its order.
const SIN_COS_CONSTANTS: [f64; 21] = {
    use graspc_runtime::math as m;
    [
        m::INV_PIO2,
        m::TO_INT,
        m::PIO2_1,
        m::PIO2_2,
        m::PIO2_3,
        m::PIO2_3T,
        m::S1,
        m::S2,
        m::S3,
        m::S4,
        m::S5,
        m::S6,
        m::C1,
        m::C2,
        m::C3,
        m::C4,
        m::C5,
        m::C6,
        0.5,
        1.0,
        1.0e5,
    ]
};

/// The distinct constants of `tape` (and of the inline sine and cosine): a function's
/// table.
fn constants(tape: &Tape) -> Box<[f64]> {
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    let mut add = |c: f64| {
        if seen.insert(c.to_bits()) {
            out.push(c);
        }
    };
    for op in tape.ops() {
        match *op {
            TapeOp::Add(a, b) | TapeOp::Mul(a, b) => {
                for o in [a, b] {
                    if let Operand::Const(c) = o {
                        add(c);
                    }
                }
            }
            TapeOp::Neg(a) | TapeOp::Sin(a) | TapeOp::Cos(a) => {
                if let Operand::Const(c) = a {
                    add(c);
                }
            }
        }
    }
    for &o in tape.outputs() {
        if let Operand::Const(c) = o {
            add(c);
        }
    }
    SIN_COS_CONSTANTS.iter().for_each(|&c| add(c));
    // negation (`Emitter::arith`)
    add(-1.0);
    out.into_boxed_slice()
}

/// An operand as a hashable key (constants by their bits).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum OperandKey {
    Const(u64),
    Var(usize),
    Slot(usize),
}

fn key(o: Operand) -> OperandKey {
    match o {
        Operand::Const(c) => OperandKey::Const(c.to_bits()),
        Operand::Var(i) => OperandKey::Var(i),
        Operand::Slot(s) => OperandKey::Slot(s),
    }
}

/// The operations `outputs` need that are not `placed` yet (marked now), each output's
/// operations just before it (depth-first
/// post-order from the outputs in order, the first operand's subtree first): the
/// generator's statement order, which keeps live ranges short (the tape's own order, a
/// topological order of the whole graph, keeps thousands of values alive at once, and
/// the register allocator follows the order it is given).
fn post_order(ops: &[TapeOp], outputs: &[Operand], placed: &mut [bool]) -> Vec<usize> {
    let mut order = Vec::with_capacity(ops.len());
    let mut stack: Vec<(usize, bool)> = Vec::new();
    for &o in outputs {
        let Operand::Slot(root) = o else { continue };
        stack.push((root, false));
        while let Some((k, expanded)) = stack.pop() {
            if expanded {
                order.push(k);
                continue;
            }
            if placed[k] {
                continue;
            }
            placed[k] = true;
            stack.push((k, true));
            let (a, b) = match ops[k] {
                TapeOp::Add(a, b) | TapeOp::Mul(a, b) => (Some(a), Some(b)),
                TapeOp::Neg(a) | TapeOp::Sin(a) | TapeOp::Cos(a) => (Some(a), None),
            };
            // b below a: a's subtree first
            for o in [b, a].into_iter().flatten() {
                if let Operand::Slot(s) = o
                    && !placed[s]
                {
                    stack.push((s, false));
                }
            }
        }
    }
    order
}

/// The distinct arguments of the sines and cosines that depend on no other sine or
/// cosine, in the order the outputs first need them.
fn first_level_arguments(ops: &[TapeOp], outputs: &[Operand]) -> Vec<Operand> {
    let is_trig = |k: usize| matches!(ops[k], TapeOp::Sin(_) | TapeOp::Cos(_));
    // whether a slot's value needs a sine or cosine
    let mut below = vec![false; ops.len()];
    for (k, op) in ops.iter().enumerate() {
        let (a, b) = match *op {
            TapeOp::Add(a, b) | TapeOp::Mul(a, b) => (Some(a), Some(b)),
            TapeOp::Neg(a) | TapeOp::Sin(a) | TapeOp::Cos(a) => (Some(a), None),
        };
        below[k] = [a, b].into_iter().flatten().any(|o| match o {
            Operand::Slot(s) => is_trig(s) || below[s],
            _ => false,
        });
    }
    let mut placed = vec![false; ops.len()];
    let mut seen = std::collections::HashSet::new();
    let mut out = Vec::new();
    for k in post_order(ops, outputs, &mut placed) {
        if let TapeOp::Sin(a) | TapeOp::Cos(a) = ops[k]
            && !below[k]
            && seen.insert(key(a))
        {
            out.push(a);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use graspc_codegen::expr::Graph;

    /// The tape evaluated operation by operation in Rust, sines and cosines by the
    /// runtime's `sin_cos` (one lane of `sin_cos_n`): what the unfused compiled code
    /// must reproduce bit for bit.
    fn reference(tape: &Tape, vars: &[f64]) -> Vec<f64> {
        let mut slots: Vec<f64> = Vec::new();
        let get = |o: Operand, slots: &Vec<f64>| match o {
            Operand::Const(c) => c,
            Operand::Var(i) => vars[i],
            Operand::Slot(s) => slots[s],
        };
        for op in tape.ops() {
            let v = match *op {
                TapeOp::Add(a, b) => get(a, &slots) + get(b, &slots),
                TapeOp::Mul(a, b) => get(a, &slots) * get(b, &slots),
                TapeOp::Neg(a) => -get(a, &slots),
                TapeOp::Sin(a) => graspc_runtime::math::sin_cos(get(a, &slots)).0,
                TapeOp::Cos(a) => graspc_runtime::math::sin_cos(get(a, &slots)).1,
            };
            slots.push(v);
        }
        tape.outputs().iter().map(|&o| get(o, &slots)).collect()
    }

    /// Sines and cosines of first-level arguments (vector pairs, one left alone), of a
    /// second level (scalar), products, sums, negations folded or not, constant and
    /// variable outputs, over two input and two output segments.
    fn program() -> (Tape, Vec<(usize, usize)>) {
        let mut g = Graph::new(3);
        let (x0, x1, x2) = (g.var(0), g.var(1), g.var(2));
        let three = g.constant(3.0);
        let a = g.mul(x1, three);
        let a = g.add(a, x2);
        let (s0, c0, sa, ca) = (g.sin(x0), g.cos(x0), g.sin(a), g.cos(a));
        let s2 = g.sin(x2);
        let p = g.mul(s0, c0);
        let p = g.add(p, x2);
        let deep = g.sin(p);
        let n = g.neg(x0);
        let q = g.mul(n, x1);
        let q = g.add(q, x2);
        let m = g.neg(x1);
        let r = g.add(x0, m);
        let k = g.constant(2.5);
        let outs = [s0, c0, sa, ca, s2, deep, q, r, k, x2];
        let tape = g.tape(&outs);
        let dest = vec![
            (1, 0),
            (0, 3),
            (1, 4),
            (0, 0),
            (1, 2),
            (0, 1),
            (1, 1),
            (0, 2),
            (1, 3),
            (1, 5),
        ];
        (tape, dest)
    }

    fn run(p: &Program, x: [f64; 3]) -> Vec<f64> {
        let (mut o0, mut o1) = ([f64::NAN; 4], [f64::NAN; 6]);
        p.call(0, [&x[..2], &x[2..]], [&mut o0, &mut o1]);
        let (_, dest) = program();
        dest.iter()
            .map(|&(s, i)| if s == 0 { o0[i] } else { o1[i] })
            .collect()
    }

    /// The test program compiled, unfused or with FMA contraction, and its tape.
    fn compiled(fused: bool) -> (Program, Tape) {
        let (tape, dest) = program();
        let (ins, outs) = (Segments(vec![2, 1]), Segments(vec![4, 6]));
        let f = Function {
            name: "test",
            tape: &tape,
            inputs: &ins,
            outputs: &outs,
            dest: &dest,
        };
        let p = Program::compile_with(&[f], fused).expect("compiles");
        (p, tape)
    }

    #[test]
    fn unfused_code_is_the_reference_bit_for_bit() {
        let (p, tape) = compiled(false);
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let cases: Vec<[f64; 3]> = (0..2000)
            .map(|_| {
                [
                    100.0 * next() - 50.0,
                    8.0 * next() - 4.0,
                    2.0 * next() - 1.0,
                ]
            })
            .collect();
        for x in cases {
            let got = run(&p, x);
            let want = reference(&tape, &x);
            for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                assert_eq!(
                    g.to_bits(),
                    w.to_bits(),
                    "output {k} at {x:?}: {g:e} vs {w:e}"
                );
            }
        }
        // outside the inline range (a first-level argument, a second-level one, the
        // third variable through both): the call is the tape's, as the interpreter's
        for x in [[3.0e5, 0.5, 0.25], [0.5, 4.0e5, -0.25], [-0.0, 0.0, 1.0e6]] {
            let got = run(&p, x);
            let mut want = vec![0.0; tape.n_outputs()];
            tape.eval(&x, &mut Vec::new(), &mut want);
            for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                assert_eq!(g.to_bits(), w.to_bits(), "output {k} at {x:?}");
            }
        }
    }

    #[test]
    fn fused_code_differs_by_roundings_only() {
        let (p, tape) = compiled(true);
        for x in [[0.3, -1.2, 0.7], [12.0, 3.5, -0.9], [-40.0, 0.1, 0.2]] {
            let got = run(&p, x);
            let want = reference(&tape, &x);
            for (k, (g, w)) in got.iter().zip(&want).enumerate() {
                // one fused product per output here, each within a few ulps
                assert!(
                    (g - w).abs() <= 8.0 * f64::EPSILON * w.abs().max(1.0),
                    "output {k}"
                );
            }
        }
    }

    #[test]
    fn a_layout_that_does_not_fit_is_an_error() {
        let (tape, dest) = program();
        let (ins, outs) = (Segments(vec![2]), Segments(vec![4, 6]));
        let f = Function {
            name: "short",
            tape: &tape,
            inputs: &ins,
            outputs: &outs,
            dest: &dest,
        };
        assert!(matches!(
            Program::compile(&[f]),
            Err(JitError::Layout { .. })
        ));
    }
}
