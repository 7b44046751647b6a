"""A speed-up of Taichi's Python front end, in a file of its own that imports only Taichi: the checker's child
(exercises/checker/runner.py), which may not import biyon's packages, loads this file by its path too."""


def memoise_source_positions():
    """Taichi's front end formats, for every AST node of every kernel it builds, the caret picture of the node's
    place in the source that an error message would show (with textwrap), whether or not an error comes: a third
    of the front end's time, paid again for each Scene (a data-oriented kernel is built per instance). The text
    depends only on the node's place in its function's source, so it is formatted once per place. Left alone if
    Taichi's front end is not the one this was written against."""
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
