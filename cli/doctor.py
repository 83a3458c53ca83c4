"""``tripsmt doctor``: what this machine gives the code sandbox (each wall, standing or why not)."""

from __future__ import annotations

from tripsmt.cli.common import JsonOption, console, print_json, reported_errors


def doctor_command(json_out: bool = JsonOption) -> None:
    """What this machine gives the code sandbox: which walls stand, and why any do not.

    It starts a real sandbox child and reports what the child put up. The walls: the Python guard, no network (a new network namespace), the filesystem (Landlock:
    nothing opened outside the child's work folder), an unprivileged user of its own, no new
    privileges, the system-call filter (seccomp), resource limits, and dying with its parent.
    A wall the machine cannot give is named with the reason.

    \b
    Exit codes: 0 the sandbox runs (whatever stands), 5 its process cannot start.
    """
    from rich.table import Table
    from tripsmt.planner.sandbox.doctor import examine

    with reported_errors():
        report = examine()
    if json_out:
        print_json(report)
        return
    table = Table("wall", "stands", "how, or why not", title="the code sandbox on this machine")
    for name, wall in report["sandbox"]["walls"].items():
        table.add_row(name.replace("_", " "), "[green]yes[/]" if wall["stands"] else "[bold red]no[/]",
                      wall["how"] if wall["stands"] else wall["reason"])
    console.print(table)
    system = report["system"]
    console.print(f"[dim]{system['os']} {system['kernel']} ({system['machine']}), Python {system['python']}, "
                  f"z3 {system['z3']}, uid {system['uid']}, Landlock ABI {system['landlock_abi']}; "
                  f"the child started in {report['sandbox']['start_seconds']:.2f} s[/]", highlight=False)
