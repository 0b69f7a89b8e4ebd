"""JSON paths of the nulls of a document (tests: every null of hoverlta's JSON is explained)."""


def null_paths(obj: object, path: str = "") -> list[str]:
    """The dotted paths of every null leaf; a list holding a null counts as its own path.

    Parameters
    ----------
    obj : object
        A parsed JSON document.
    path : str
        The path of ``obj`` itself.
    """
    if obj is None:
        return [path]
    if isinstance(obj, dict):
        return [p for k, v in obj.items() for p in null_paths(v, f"{path}.{k}" if path else k)]
    if isinstance(obj, list):
        if any(v is None for v in obj):
            return [path]
        return [p for i, v in enumerate(obj) for p in null_paths(v, f"{path}[{i}]")]
    return []


def unexplained_nulls(document: dict) -> set[str]:
    """Nulls of an ``analyze`` or ``mass`` JSON document without a reason under
    ``"undefined"``, and reasons for values that are there (the symmetric difference).
    The modes' period, damping ratio and time constant are null by definition."""
    nulls = {p for p in null_paths(document) if not p.startswith(("modes[", "coupled_modes["))}
    return nulls ^ set(document.get("undefined", {}))
