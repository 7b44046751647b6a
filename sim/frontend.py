"""A speed-up of Taichi's Python front end, in a file of its own that imports only Taichi: the checker's child
(exercises/checker/runner.py), which may not import biyon's packages, loads this file by its path too."""


def quick_taichi_import():
    """Every @ti.kernel and @ti.func asks whether it is defined inside a class by reading its caller's source line
    through inspect.getframeinfo, which looks up the frame's module among all modules each time: Taichi's own
    hundred kernels pay that at its import, and each of ours when it is defined. Here the same line comes from
    linecache: during Taichi's import (whichever module imports it first, through a one-time import hook), and
    for every definition after it. A Taichi imported already keeps what its import paid."""
    import sys

    if "taichi" in sys.modules:
        _quick_class_test()
    elif not any(isinstance(f, _QuickTaichi) for f in sys.meta_path):
        sys.meta_path.insert(0, _QuickTaichi())


class _QuickTaichi:
    """The import hook of quick_taichi_import: Taichi's own import, with inspect.getframeinfo reading one line
    from linecache while it runs; then the hook leaves."""

    def find_spec(self, name, path=None, target=None):
        if name != "taichi":
            return None
        import importlib.machinery
        import sys

        sys.meta_path.remove(self)
        spec = importlib.machinery.PathFinder.find_spec(name, path)
        if spec is None or not hasattr(spec.loader, "exec_module"):
            return spec
        spec.loader = _QuickLoader(spec.loader)
        return spec


class _QuickLoader:
    """Taichi's own loader (anything else asked of it is the loader's), running its module as the hook says."""

    def __init__(self, loader):
        self.loader = loader

    def __getattr__(self, name):
        return getattr(self.loader, name)

    def create_module(self, spec):
        return self.loader.create_module(spec)

    def exec_module(self, module):
        import inspect

        original = inspect.getframeinfo

        def frame_line(frame, context=1):
            if context != 1 or not hasattr(frame, "f_code"):
                return original(frame, context)
            return inspect.Traceback(*_caller_line(frame), 0)

        inspect.getframeinfo = frame_line
        try:
            self.loader.exec_module(module)
        finally:
            inspect.getframeinfo = original
        _quick_class_test()


def _caller_line(frame):
    """(file, line number, function, [source line]) of where a frame is, as inspect.getframeinfo(frame, 1) gives
    them, the line read from linecache."""
    import linecache

    code, lineno = frame.f_code, frame.f_lineno
    return code.co_filename, lineno, code.co_name, [linecache.getline(code.co_filename, lineno, frame.f_globals)]


def _quick_class_test():
    """Taichi's kernel_impl._inside_class, from linecache (see quick_taichi_import); left alone if
    Taichi's is not the one this was written against."""
    import sys

    try:
        from taichi.lang import kernel_impl
    except ImportError:
        return
    patterns = getattr(kernel_impl, "_KERNEL_CLASS_STACKFRAME_STMT_RES", None)
    original = getattr(kernel_impl, "_inside_class", None)
    if patterns is None or original is None or getattr(original, "quick", False):
        return

    def _inside_class(level_of_class_stackframe):
        try:
            line = _caller_line(sys._getframe(level_of_class_stackframe))[3][0].strip()
        except ValueError:  # no frame that deep
            return False
        return any(p.match(line) for p in patterns)

    _inside_class.quick = True
    kernel_impl._inside_class = _inside_class


def memoise_front_end():
    """Taichi's front end repeats text work that depends only on a function's source, each time it builds a kernel
    (a data-oriented kernel is built per instance, a ti.func once per call site): memoised here, and the debug text
    of each field shortened; each part left alone if Taichi's front end is not the one this was written against."""
    _memoise_source_positions()
    _memoise_sources()
    _short_declaration_tracebacks()


def _memoise_source_positions():
    """For every AST node of every kernel it builds, Taichi formats the caret picture of the node's place in the
    source that an error message would show (with textwrap), whether or not an error comes. The text depends only
    on the node's place in its function's source, so it is formatted once per place."""
    try:
        from taichi.lang.ast.ast_transformer_utils import ASTTransformerContext as Ctx
    except ImportError:
        return
    original = getattr(Ctx, "get_pos_info", None)
    if original is None or getattr(original, "memoised", False):
        return
    texts = {}

    def get_pos_info(self, node):
        try:
            key = (self.file, self.lineno_offset, self.indent, self.func.func.__name__, type(node), node.lineno,
                   node.end_lineno, node.col_offset, node.end_col_offset)  # fmt: skip
        except AttributeError:
            return original(self, node)
        text = texts.get(key)
        if text is None:
            text = texts[key] = original(self, node)
        return text

    get_pos_info.memoised = True
    Ctx.get_pos_info = get_pos_info


def _memoise_sources():
    """Before it builds a kernel or inlines a ti.func, Taichi finds the function's source (inspect: its module
    looked up among all, its file tokenised) and refills each line with textwrap. A function's code object
    stands for the source it was compiled from, so its lines are found once per code object (a file loaded again
    is new code: the checker's variants, a live reload), and each line and block is refilled once."""
    import textwrap
    import types

    try:
        from taichi.lang import kernel_impl
        from taichi.lang.ast import checkers
    except ImportError:
        return
    if getattr(kernel_impl.getsourcelines, "memoised", False):
        return
    if not all(hasattr(kernel_impl, n) for n in ("getsourcefile", "getsourcelines", "textwrap")):
        return

    def by_code(original):
        found = {}

        def memo(obj):
            code = getattr(obj, "__code__", None)
            if code is None:
                return original(obj)
            if code not in found:
                found[code] = original(obj)
            return found[code]

        memo.memoised = True
        return memo

    def by_text(original):
        done = {}

        def memo(text, **kw):
            key = (text, tuple(sorted(kw.items())))
            if key not in done:
                done[key] = original(text, **kw)
            return done[key]

        return memo

    kernel_impl.getsourcefile = by_code(kernel_impl.getsourcefile)
    kernel_impl.getsourcelines = by_code(kernel_impl.getsourcelines)
    kernel_impl.textwrap = types.SimpleNamespace(fill=by_text(textwrap.fill), dedent=by_text(textwrap.dedent))
    for name in ("getsourcefile", "getsourcelines"):
        if hasattr(checkers, name):
            setattr(checkers, name, getattr(kernel_impl, name))


DECLARATION_FRAMES = 8  # the frames nearest a field's declaration that its debug text keeps


def _short_declaration_tracebacks():
    """Taichi formats the whole call stack as text for every field and SNode it creates (for an error message
    about that field, should one come), reading each frame's source line: under a deep stack (a test runner, a
    window's loop) that is most of what making a scene's fields costs. Only the frames nearest the declaration
    are formatted here, which is where such a message points."""
    import traceback

    try:
        from taichi.lang import _ndarray, impl, matrix, snode, util
    except ImportError:
        return
    original = getattr(util, "get_traceback", None)
    if original is None or getattr(original, "shortened", False):
        return

    def get_traceback(stacklevel=1):
        frames = traceback.extract_stack(limit=DECLARATION_FRAMES + stacklevel + 1)[: -1 - stacklevel]
        return "".join(traceback.format_list(frames))

    get_traceback.shortened = True
    for module in (util, impl, matrix, snode, _ndarray):
        if getattr(module, "get_traceback", None) is original:
            module.get_traceback = get_traceback


def data_oriented(cls):
    """ti.data_oriented, with a quicker way to the attributes that are not kernels. Taichi's class routes every
    attribute read (each self.x in Python, and in each kernel that the front end builds) through a Python function
    that looks for a kernel to bind or a property of that class; any other name (a field, a number, a ti.func, a
    plain method) is read here as Python reads it, which is what that function returns for it."""
    import types

    import taichi as ti

    cls = ti.data_oriented(cls)
    slow = cls.__getattribute__
    plain = {}  # (type, name) -> the name is neither a kernel nor a property on any class of the type's MRO
    functions = (types.FunctionType, types.MethodType)

    def is_plain(kind, item):
        for k in kind.__mro__:
            if item in k.__dict__:
                a = k.__dict__[item]
                a = getattr(a, "__func__", a)  # a staticmethod's or classmethod's function
                return not isinstance(a, property) and not hasattr(a, "_is_wrapped_kernel")
        return True

    def __getattribute__(self, item):
        kind = type(self)
        ok = plain.get((kind, item))
        if ok is None:
            ok = plain[kind, item] = is_plain(kind, item)
        if ok:
            value = object.__getattribute__(self, item)
            if not isinstance(value, functions) or not hasattr(value, "_is_wrapped_kernel"):
                return value
        return slow(self, item)

    cls.__getattribute__ = __getattribute__
    return cls
