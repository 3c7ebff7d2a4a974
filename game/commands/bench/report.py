"""How bench figures are printed: a few lines per case, or one table row per case."""

from __future__ import annotations


def _spread(s: dict, unit: str = "ms") -> str:
    cpu = f", cpu {s['cpu_ms']:.3f}" if "cpu_ms" in s else ""
    return f"p10 {s[f'p10_{unit}']:.3f}, p90 {s[f'p90_{unit}']:.3f}{cpu}, n={s['samples']}"


def describe(r: dict) -> list[str]:
    """The human-readable lines of one case's result."""
    case = r["case"]
    if case == "gym":
        from game.commands.bench.gym import describe as gym_line

        return [gym_line(r)]
    if case == "scene":
        what = "one particle array" if r["particles"] else "one object each"
        lines = [f"scene      {r['spheres']} spheres, {r['billboards']} billboards ({what}) at "
                 f"{r['size']}: {r['median_ms']:.3f} ms per frame ({_spread(r)})"]
        if "floor" in r:
            f = r["floor"]
            lines.append(f"           raw-GL floor {f['median_ms']:.3f} ms ({_spread(f)}); "
                         f"ratio {r['ratio']:.2f}")
        return lines
    if case == "sim":
        ratio = f"; {r['ratio']:.2f}x {r['ratio_to']} ships" if "ratio" in r else ""
        return [f"sim        {r['ships']} ships: {r['median_ms']:.3f} ms per step ({_spread(r)})"
                f"{ratio}; objects at the end {r['objects_at_end']}"]
    if case == "particles":
        k = r["kernel"]
        return [f"particles  {r['count']} particles: {r['median_ms']:.3f} ms per update "
                f"({_spread(r)})",
                f"           bare numpy kernel {k['median_ms']:.3f} ms ({_spread(k)}); "
                f"ratio {r['ratio']:.2f}"]
    if case == "explosion":
        from game.commands.bench.explosion import describe_explosion

        return describe_explosion(r)
    if case in ("small", "step"):
        from game.commands.bench.small import describe_small, describe_steps

        return describe_small(r) if case == "small" else describe_steps(r)
    if case == "startup":
        return [f"startup    {r['level']}: {r['median_s']:.3f} s to the first presented frame "
                f"({_spread(r, 's')})"]
    label = f"{r['count']} trolls" if case == "trolls" else r["level"]
    lines = [f"{case:10s} {label} at {r['size']}: {r['median_ms']:.3f} ms per frame "
             f"= {r['fps']:.0f} fps ({_spread(r)})",
             f"           step {r['step']['median_ms']:.3f} ms + draw "
             f"{r['draw']['median_ms']:.3f} ms; objects {r['objects']}"]
    if "sim" in r:
        lines.append(f"           simulation alone {r['sim']['median_ms']:.3f} ms per step "
                     f"({_spread(r['sim'])})")
    return lines


HEADER = (f"{'case':34s} {'median':>10s} {'p10-p90':>17s} {'cpu':>8s} {'reference':>10s} "
          f"{'ratio':>6s}  target")


def row(label: str, r: dict, target: str = "", ok: bool | None = None) -> str:
    """One table row: the headline figure, its spread, the reference and the ratio."""
    unit = "s" if "median_s" in r else "ms"
    med, lo, hi = r[f"median_{unit}"], r[f"p10_{unit}"], r[f"p90_{unit}"]
    ref = r.get("floor") or r.get("kernel")
    ref_text = f"{ref['median_ms']:.2f} ms" if ref else ""
    ratio = f"{r['ratio']:.2f}" if "ratio" in r else ""
    verdict = "" if ok is None else ("ok" if ok else "MISSED")
    cpu = f"{r['cpu_ms']:.2f} ms" if "cpu_ms" in r else ""
    return (f"{label:34s} {med:7.3f} {unit:2s} {lo:7.2f}-{hi:<7.2f}{unit:2s} {cpu:>8s}"
            f" {ref_text:>10s} {ratio:>6s}  {target} {verdict}").rstrip()


def print_table(label: str | None, r: dict | None = None, target: str = "",
                ok: bool | None = None) -> None:
    """The suite's printer: the header for ``label`` None, else one row as it is ready."""
    if label is None:
        print(HEADER)
        print("-" * len(HEADER), flush=True)
        return
    print(row(label, r, target, ok), flush=True)
