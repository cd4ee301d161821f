#!/usr/bin/env python3
"""The hot loops of a run, weighed without a clock: executed instructions from callgrind, cycles from llvm-mca.

On a shared guest whose speed swings by 1.5x within minutes, a timed A/B cannot resolve a few per cent. This
reads a callgrind profile made with `--dump-instr=yes`, finds the loops (backward jumps) of the functions
whose names contain PATTERN, and prints for each loop that ran (its back jump taken) its instructions, how often its back jump ran, its
share of the run's executed instructions, the stack references in its body (spills), and llvm-mca's
steady-state cycles per iteration for a CPU model (MCA_CPU, znver3 by default; a static model that assumes
L1 hits, so it weighs a change to a loop body, not the memory traffic). Used for "Where the time goes" in
docs/performance.md. Needs valgrind, binutils' objdump and llvm-mca (`apt-get install valgrind llvm-15`);
without llvm-mca the cycles print as nan.

  OMP_NUM_THREADS=1 valgrind --tool=callgrind --dump-instr=yes --callgrind-out-file=cg.out \\
      build/fragsph run --threads 1 --set body.diameter="6.35 mm" --set run.max_steps=8 -q --out DIR
  tools/hot_loops.py cg.out build/fragsph gather_force [--min-share 1] [--mca llvm-mca-15] [--cpu znver3]
"""
import argparse
import collections
import re
import shutil
import subprocess
import sys
import tempfile


def instruction_costs(path):
    """Self cost per instruction address (positions: instr line; calls= lines carry inclusive costs)."""
    cost, last, skip_next = collections.Counter(), 0, False
    for line in open(path):
        if line.startswith("calls="):
            skip_next = True
            continue
        if not line or line[0] not in "0123456789+-*":
            continue
        parts = line.split()
        p = parts[0]
        if p.startswith("0x"):
            addr = int(p, 16)
        elif p[0] in "+-":
            step = int(p[1:], 16 if p[1:].startswith("0x") else 10)
            addr = last + step if p[0] == "+" else last - step
        elif p == "*":
            addr = last
        else:
            continue
        last = addr
        if skip_next:
            skip_next = False
            continue
        if len(parts) > 2:
            cost[addr] += int(parts[2])
    return cost


def functions(binary, pattern):
    """{name: [(address, instruction text)]} for the functions whose demangled names contain pattern."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", "-C", binary], capture_output=True,
                         text=True, check=True).stdout
    found, name = {}, None
    for line in out.splitlines():
        head = re.match(r"[0-9a-f]+ <(.*)>:$", line)
        if head:
            name = head.group(1) if pattern in head.group(1) else None
            if name:
                found[name] = []
            continue
        row = re.match(r"\s+([0-9a-f]+):\s+(.*)", line)
        if name and row:
            found[name].append((int(row.group(1), 16), row.group(2)))
    return found


def mca_cycles(body, mca, cpu, iterations=200):
    """llvm-mca's cycles per iteration of a loop body (jumps dropped, comments stripped)."""
    text = "\n".join(re.sub(r"#.*", "", ins).strip() for ins in body if not ins.startswith("j"))
    with tempfile.NamedTemporaryFile("w", suffix=".s") as f:
        f.write(text + "\n")
        f.flush()
        res = subprocess.run([mca, f"-mcpu={cpu}", f"-iterations={iterations}", f.name], capture_output=True,
                             text=True)
    m = re.search(r"Total Cycles:\s+(\d+)", res.stdout)
    return int(m.group(1)) / iterations if m else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("profile")
    ap.add_argument("binary")
    ap.add_argument("pattern", help="part of the demangled function name")
    ap.add_argument("--min-share", type=float, default=1.0, help="smallest share of the run [%%] to print")
    ap.add_argument("--max-body", type=int, default=600,
                    help="longest loop body to print (the outer loops around inner ones are not modelled)")
    ap.add_argument("--mca", default=shutil.which("llvm-mca-15") or shutil.which("llvm-mca"))
    ap.add_argument("--cpu", default="znver3")
    args = ap.parse_args()
    cost = instruction_costs(args.profile)
    total = sum(cost.values())
    print(f"run: {total:.4e} instructions")
    for name, rows in functions(args.binary, args.pattern).items():
        fn = sum(cost.get(a, 0) for a, _ in rows)
        if fn == 0:
            continue
        print(f"\n{name[:150]}\n  {fn:.4e} instructions, {100 * fn / total:.1f} % of the run")
        index = {a: i for i, (a, _) in enumerate(rows)}
        for i, (a, ins) in enumerate(rows):
            jump = re.match(r"j\w+\s+([0-9a-f]+)", ins)
            if not jump or int(jump.group(1), 16) > a or int(jump.group(1), 16) not in index:
                continue
            j = index[int(jump.group(1), 16)]
            c = sum(cost.get(rows[k][0], 0) for k in range(j, i + 1))
            if 100 * c / total < args.min_share or cost.get(a, 0) == 0 or i - j + 1 > args.max_body:
                continue
            body = [ins for _, ins in rows[j:i + 1]]
            spills = sum(1 for ins in body if "(%rsp)" in ins or "(%rbp)" in ins)
            cyc = mca_cycles(body, args.mca, args.cpu) if args.mca else float("nan")
            print(f"  loop {rows[j][0]:x}-{a:x}: {len(body)} instructions, back jump {cost.get(a, 0)} times, "
                  f"{100 * c / total:.1f} % of the run, {spills} stack references, {cyc:.1f} cycles an "
                  f"iteration ({args.cpu}, llvm-mca)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
