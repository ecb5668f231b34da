r"""Build the single-state form from the stages: inline them into flat float code.

A Python call costs as much as a dozen float operations, and one state of the
robot is a few hundred operations spread over some forty stage calls. The
single-state form is therefore not called stage by stage: :func:`compile_driver`
takes a driver written as calls of the functions of :mod:`.stages` (one line a
stage and a leg, per-leg constants as literals), replaces each call by the
body of the stage (recursively, with fresh names), folds the constants
(``x * 1.0``, ``x * 0.0``, ``x + 0.0`` and operations on two literals, exact
for the finite values the checks let through), propagates them and drops what
is not used, and compiles the result. The arithmetic is the stages' own, in
their order: nothing is written twice.
"""

from __future__ import annotations

import ast
import copy
import inspect
import itertools
import math
import pickle
import textwrap

from . import stages as S

_counter = itertools.count()


def _stage_defs():
    defs = {}
    for name, fn in vars(S).items():
        if inspect.isfunction(fn) and fn.__module__ == S.__name__:
            node = ast.parse(textwrap.dedent(inspect.getsource(fn))).body[0]
            body = [st for st in node.body if not (isinstance(st, ast.Expr)
                                                    and isinstance(st.value, ast.Constant))]
            defs[name] = ([a.arg for a in node.args.args], body)
    return defs


_DEFS = None


def _stage_name(call):
    f = call.func
    if isinstance(f, ast.Attribute) and isinstance(f.value, ast.Name) and f.value.id == "S":
        return f.attr
    if isinstance(f, ast.Name) and f.id in _DEFS:
        return f.id
    return None


class _Sub(ast.NodeTransformer):
    """Rename a stage's locals and substitute its parameters."""

    def __init__(self, mapping):
        self.mapping = mapping

    def visit_Name(self, node):
        new = self.mapping.get(node.id)
        if new is None:
            return node
        if isinstance(new, ast.AST):
            return ast.copy_location(_clone(new), node)
        return ast.copy_location(ast.Name(id=new, ctx=node.ctx), node)


def _clone(node):
    return ast.parse(ast.unparse(node), mode="eval").body


def _copy_tree(nodes):
    """A deep copy of a list of AST nodes (a pickle round trip: the same nodes, twice as fast as
    ``copy.deepcopy``; a robot's drivers copy the stages' bodies thousands of times)."""
    return pickle.loads(pickle.dumps(nodes, pickle.HIGHEST_PROTOCOL))


def _names(target):
    if isinstance(target, ast.Name):
        return [target.id]
    return [e.id for e in target.elts]


def _inline(stmts):
    """Statements with every statement-level stage call (``targets = stage(...)``) replaced by its body."""
    out = []
    for st in stmts:
        call = st.value if isinstance(st, ast.Assign) else None
        name = _stage_name(call) if isinstance(call, ast.Call) else None
        if name is None:
            out.append(st)
            continue
        params, body = _DEFS[name]
        uid = next(_counter)
        mapping = {}
        pre = []
        for p, a in zip(params, call.args):
            if isinstance(a, (ast.Name, ast.Constant)) or (
                    isinstance(a, ast.UnaryOp) and isinstance(a.operand, ast.Constant)):
                mapping[p] = a
            else:
                tmp = f"_{p}_{uid}"
                pre.append(ast.Assign(targets=[ast.Name(id=tmp, ctx=ast.Store())], value=a))
                mapping[p] = tmp
        local = {}
        new = []
        for bst in _copy_tree(body):
            if isinstance(bst, ast.Assign):
                for n in _names(bst.targets[0]):
                    local[n] = f"{n}_{uid}"
            sub = _Sub({**mapping, **local})
            if isinstance(bst, ast.Return):
                value = sub.visit(bst.value)
                tgt = st.targets[0]
                if isinstance(value, ast.Tuple) and isinstance(tgt, ast.Tuple):
                    for t, v in zip(tgt.elts, value.elts):
                        new.append(ast.Assign(targets=[t], value=v))
                else:
                    new.append(ast.Assign(targets=[tgt], value=value))
            else:
                new.append(sub.visit(bst))
        out.extend(_inline(pre + new))
    return out


def _c(node):
    return isinstance(node, ast.Constant) and isinstance(node.value, float)


class _Fold(ast.NodeTransformer):
    """Fold operations on literals and the identities of 0 and 1; substitute known values."""

    def __init__(self, known):
        self.known = known

    def visit_Name(self, node):
        if isinstance(node.ctx, ast.Load) and node.id in self.known:
            return _clone(self.known[node.id])
        return node

    def visit_UnaryOp(self, node):
        self.generic_visit(node)
        if isinstance(node.op, ast.USub) and _c(node.operand):
            return ast.Constant(value=-node.operand.value)
        return node

    def visit_BinOp(self, node):
        self.generic_visit(node)
        a, b, op = node.left, node.right, node.op
        if _c(a) and _c(b):
            fn = {ast.Add: float.__add__, ast.Sub: float.__sub__, ast.Mult: float.__mul__}.get(type(op))
            if fn is not None:
                return ast.Constant(value=fn(a.value, b.value))
        if isinstance(op, ast.Mult):
            for x, y in ((a, b), (b, a)):
                if _c(x) and x.value == 0.0:
                    return ast.Constant(value=0.0)
                if _c(x) and x.value == 1.0:
                    return y
        if isinstance(op, ast.Add):
            if _c(b) and b.value == 0.0:
                return a
            if _c(a) and a.value == 0.0:
                return b
        if isinstance(op, ast.Sub):
            if _c(b) and b.value == 0.0:
                return a
            if _c(a) and a.value == 0.0:
                return ast.UnaryOp(op=ast.USub(), operand=b)
        return node


def _optimise(stmts, results):
    """Constant and copy propagation, folding, and removal of unused assignments."""
    known, out = {}, []
    for st in stmts:
        if isinstance(st, ast.Assign) and isinstance(st.targets[0], ast.Name):
            st.value = _Fold(known).visit(st.value)
            v = st.value
            if _c(v) or isinstance(v, ast.Name) or (isinstance(v, ast.UnaryOp) and _c(v.operand)):
                known[st.targets[0].id] = v
                continue
        elif isinstance(st, (ast.Assign, ast.AugAssign)):
            st.value = _Fold(known).visit(st.value)
        out.append(st)
    res = [_Fold(known).visit(ast.Name(id=r, ctx=ast.Load())) for r in results]
    used = set()
    for r in res:
        used |= {n.id for n in ast.walk(r) if isinstance(n, ast.Name)}
    kept = []
    for st in reversed(out):
        names = _names(st.targets[0]) if isinstance(st, ast.Assign) else []
        if names and not used.intersection(names):
            continue
        used |= {n.id for n in ast.walk(st) if isinstance(n, ast.Name) and n.id not in names}
        kept.append(st)
    return kept[::-1], res


def compile_driver(name, args, body, results, namespace=None):
    """Compile ``def name(*args): <body>; return (results)`` with the stages inlined.

    ``body`` is source text: assignments, one stage call or expression each;
    ``results`` the names returned (a tuple). Returns the function; its
    source is kept in its ``source`` attribute.
    """
    global _DEFS
    if _DEFS is None:
        _DEFS = _stage_defs()
    stmts = _inline(ast.parse(textwrap.dedent(body)).body)
    stmts, res = _optimise(stmts, results)
    fn = ast.FunctionDef(name=name, args=ast.arguments(
        posonlyargs=[], args=[ast.arg(arg=a) for a in args], kwonlyargs=[], kw_defaults=[],
        defaults=[]), body=stmts + [ast.Return(value=ast.Tuple(elts=res, ctx=ast.Load()))],
        decorator_list=[], returns=None, type_params=[])
    mod = ast.fix_missing_locations(ast.Module(body=[fn], type_ignores=[]))
    src = ast.unparse(mod)
    ns = {"math": math, **{k: v for k, v in vars(S).items() if isinstance(v, float)},
          **(namespace or {})}
    exec(compile(src, f"<prp3lib.engine {name}>", "exec"), ns)
    f = ns[name]
    f.source = src
    return f


# ---------------------------------------------------------------------------
# the block form: the same inlined statements as numpy ufunc calls into buffers
# ---------------------------------------------------------------------------
_UFUNC = {ast.Add: "np_add", ast.Sub: "np_subtract", ast.Mult: "np_multiply", ast.Div: "np_divide"}

#: The ufuncs the generated code calls, bound as plain names, each called with its output
#: positional (cheaper than a lookup in ``np`` and an ``out=`` keyword, some 2000 calls a call
#: of the block form at N = 1e5).
_UFUNCS = ("add", "subtract", "multiply", "divide", "negative", "cos", "sin", "tanh", "copyto")


class _Leg(ast.NodeTransformer):
    """An expression over leg arrays, written for leg ``j`` alone: ``x`` -> ``x[j]``, ``p`` -> ``base[perm[j]]``."""

    def __init__(self, gen, j):
        self.gen, self.j = gen, j

    def visit_Name(self, node):
        if node.id in self.gen.perm:
            base, perm = self.gen.perm[node.id]
            return ast.Subscript(value=ast.Name(id=base, ctx=ast.Load()),
                                 slice=ast.Constant(value=perm[self.j]), ctx=ast.Load())
        if self.gen.shape.get(node.id) in ("l", "c"):
            return ast.Subscript(value=node, slice=ast.Constant(value=self.j), ctx=ast.Load())
        return node

    def visit_Subscript(self, node):               # already a row
        return node


class _BlockGen:
    """Code of straight-line statements over arrays with every operation written ``out=`` a buffer.

    ``shape`` of each name: ``"s"`` a float, ``"c"`` a (3, 1) column, ``"r"`` a
    (k,) row, ``"l"`` a (3, k) leg array. Buffers of rows and leg arrays are
    taken from two pools and given back after a name's last use.
    """

    def __init__(self, shapes, outputs, namespace=None):
        self.shape = dict(shapes)
        self.outputs = outputs           # name -> output parameter
        self.namespace = namespace or {}
        self.perm = {}                   # name -> (leg array, its rows in the order of the legs)
        self.free = {"r": [], "l": []}
        self.count = {"r": 0, "l": 0}
        self.where = {}                  # name -> buffer expression
        self.lines = []

    def take(self, kind):
        if self.free[kind]:
            return self.free[kind].pop()
        self.count[kind] += 1
        return f"{kind.upper()}{self.count[kind] - 1}"

    def kind(self, node):
        if isinstance(node, ast.Constant):
            return "s"
        if isinstance(node, ast.Name):
            return self.shape[node.id]
        if isinstance(node, ast.Subscript):
            base = self.kind(node.value)
            return "r" if isinstance(node.slice, ast.Constant) else base
        if isinstance(node, ast.Call):
            return self.kind(node.args[0])
        if isinstance(node, ast.UnaryOp):
            return self.kind(node.operand)
        kinds = {self.kind(node.left), self.kind(node.right)}
        if "l" in kinds or kinds == {"r", "c"}:
            return "l"
        if "r" in kinds:
            return "r"
        return "c" if "c" in kinds else "s"

    def ref(self, node):
        """Source of an operand that needs no buffer (a name, a constant, a row of a leg array)."""
        if isinstance(node, ast.Name):
            return self.where.get(node.id, node.id)
        if isinstance(node, ast.Constant):
            return repr(node.value)
        if isinstance(node, ast.Subscript) and isinstance(node.slice, ast.Constant):
            return f"{self.ref(node.value)}[{node.slice.value}]"
        return None

    def plain(self, node):
        """A float or column expression, as Python source (names resolved)."""
        sub = _Sub({n: self.where.get(n, n) for n in self.where})
        return ast.unparse(sub.visit(copy.deepcopy(node)))

    def operand(self, node):
        r = self.ref(node)
        if r is None and self.kind(node) in "sc":
            r = f"({self.plain(node)})"
        return r

    def emit(self, node, dest):
        """Lines that compute ``node`` into the buffer ``dest``."""
        r = self.ref(node)
        if r is not None:
            self.lines.append(f"np_copyto({dest}, {r})")
        elif isinstance(node, ast.BinOp):
            fn = _UFUNC[type(node.op)]
            a = self.operand(node.left)
            ltmp = None
            if a is None and self.kind(node.left) == "r" and dest[:1] != "R" and \
                    self.kind(node) == "l":
                ltmp = a = self.take("r")            # a row: computed once, not per leg
                self.emit(node.left, ltmp)
            elif a is None:
                self.emit(node.left, dest)
                a = dest
            b = self.operand(node.right)
            tmp = None
            if b is None:
                kind = self.kind(node.right)
                tmp = self.take(kind)
                self.emit(node.right, tmp)
                b = tmp
            self.lines.append(f"{fn}({a}, {b}, {dest})")
            if tmp is not None:
                self.free[kind].append(tmp)
            if ltmp is not None:
                self.free["r"].append(ltmp)
        elif isinstance(node, ast.UnaryOp):
            a = self.operand(node.operand)
            if a is None:
                self.emit(node.operand, dest)
                a = dest
            self.lines.append(f"np_negative({a}, {dest})")
        elif isinstance(node, ast.Call):           # xp.cos, xp.sin
            self.lines.append(f"np_{node.func.attr}({self.ref(node.args[0])}, {dest})")
        else:
            raise ValueError(f"cannot compile {ast.unparse(node)} into the block form")

    def run(self, stmts):
        last = {}
        for i, st in enumerate(stmts):
            for n in ast.walk(st):
                if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load):
                    last[n.id] = i
        for st in reversed(stmts):                   # a row view keeps its array alive
            if isinstance(st, ast.Assign) and isinstance(st.value, ast.Subscript) and \
                    isinstance(st.value.value, ast.Name):
                base, view = st.value.value.id, st.targets[0].id
                last[base] = max(last.get(base, 0), last.get(view, 0))
        for i, st in enumerate(stmts):
            if isinstance(st, ast.AugAssign):       # ``leg[row] += value``
                tgt, val = self.ref(st.target), self.ref(st.value)
                self.lines.append(f"{_UFUNC[type(st.op)]}({tgt}, {val}, {tgt})")
            else:
                name = st.targets[0].id
                value = st.value
                if isinstance(value, ast.Subscript) and isinstance(value.slice, ast.Name) and \
                        isinstance(value.value, ast.Name):
                    # the legs in another order (the cyclic successors of the cofactors): no
                    # copy, the expressions that use it are written leg by leg
                    self.perm[name] = (value.value.id, list(self.namespace[value.slice.id]))
                    self.shape[name] = "l"
                    continue
                kind = self.kind(st.value)
                self.shape[name] = kind
                if any(isinstance(n, ast.Name) and n.id in self.perm for n in ast.walk(value)):
                    dest = self.outputs.get(name) or self.take(kind)
                    for j in range(3):
                        self.emit(_Leg(self, j).visit(copy.deepcopy(value)), f"{dest}[{j}]")
                    self.where[name] = dest
                elif kind in "sc":
                    self.lines.append(f"{name} = {self.plain(st.value)}")
                else:
                    if isinstance(st.value, ast.Subscript) and isinstance(st.value.slice, ast.Constant) \
                            and name not in self.outputs:
                        self.where[name] = self.ref(st.value)          # a view, no buffer
                    else:
                        dest = self.outputs.get(name) or self.take(kind)
                        self.emit(st.value, dest)
                        self.where[name] = dest
            for n, j in list(last.items()):          # give back the buffers of dead names
                if j == i and n in self.where and n not in self.outputs:
                    buf = self.where[n]
                    if buf[:1] in "RL" and buf[1:].isdigit():
                        self.free[buf[0].lower()].append(buf)
                    del last[n]
        return self.lines


def compile_block(name, args, shapes, body, outputs, namespace=None):
    """Compile a block driver: the stages inlined, every array operation ``out=`` a buffer.

    ``args`` are the inputs (``shapes[arg]`` in ``"s", "c", "r", "l"``),
    ``outputs`` the names whose values are written into output arrays (the
    function takes them after the inputs, then the row and leg scratch lists
    ``R`` and ``L``). Returns the function, with ``source``, ``rows`` and
    ``legs`` (the scratch buffers it needs).
    """
    global _DEFS
    if _DEFS is None:
        _DEFS = _stage_defs()
    stmts = _inline(ast.parse(textwrap.dedent(body)).body)
    kept, res = _optimise([s for s in stmts], list(outputs))
    rename = {r.id: o for o, r in zip(outputs, res) if isinstance(r, ast.Name) and r.id != o}
    if rename:                                   # an output known under another name: rename it
        kept = [_Sub(rename).visit(st) for st in kept]
    consts = {k: "s" for k, v in vars(S).items() if isinstance(v, float)}
    gen = _BlockGen({**consts, **{a: shapes[a] for a in args}}, {o: f"out_{o}" for o in outputs},
                    namespace)
    lines = gen.run(kept)
    head = [f"def {name}({', '.join(args)}, {', '.join('out_' + o for o in outputs)}, R, L):"]
    head += [f"    {','.join(f'R{i}' for i in range(gen.count['r']))}{',' if gen.count['r'] == 1 else ''} = R"
             if gen.count["r"] else "    pass"]
    head += [f"    {','.join(f'L{i}' for i in range(gen.count['l']))}{',' if gen.count['l'] == 1 else ''} = L"
             if gen.count["l"] else "    pass"]
    src = "\n".join(head + ["    " + ln for ln in lines])
    np = __import__("numpy")
    ns = {"np": np, **{f"np_{u}": getattr(np, u) for u in _UFUNCS},
          **{k: v for k, v in vars(S).items() if isinstance(v, float)}, **(namespace or {})}
    exec(compile(src, f"<prp3lib.engine {name}>", "exec"), ns)
    f = ns[name]
    f.source, f.rows, f.legs = src, gen.count["r"], gen.count["l"]
    return f
