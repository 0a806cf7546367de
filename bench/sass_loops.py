#!/usr/bin/env python3
"""Loops of one kernel in `cuobjdump -sass` output, with their instruction mix: a GPU-free look at
what the pair body costs per neighbour (static counts: a branch's both sides are counted).

  cuobjdump -sass .devbin/fibersph > k.sass     (cuobjdump: pip wheel nvidia-cuda-cuobjdump)
  bench/sass_loops.py k.sass 'InteractionBodyIfNS_11CubicKernelIfEELi1ELi2ELb0'
"""
import re
import sys


def kernel_lines(path, pattern):
    out, on = [], False
    for line in open(path):
        if 'Function :' in line:
            if on:
                break
            on = pattern in line
        elif on:
            out.append(line)
    return out


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    ins = []
    for line in kernel_lines(sys.argv[1], sys.argv[2]):
        m = re.match(r'\s*/\*([0-9a-f]{4,})\*/\s+(.*?)\s*;', line)
        if m:
            ins.append((int(m.group(1), 16), m.group(2)))
    if not ins:
        sys.exit(f'no kernel matching {sys.argv[2]!r}')
    at = {a: k for k, (a, _) in enumerate(ins)}
    print(f'{len(ins)} instructions')
    for k, (a, text) in enumerate(ins):
        targets = re.findall(r'0x[0-9a-f]+', text) if 'BRA' in text else []
        t = int(targets[-1], 16) if targets else None
        if t is None or t > a or t not in at:
            continue  # only backward branches close a loop
        body = [s for _, s in ins[at[t]:k + 1]]
        ops = {}
        for s in body:
            op = s.split()[1 if s.startswith('@') else 0].split('.')[0]
            ops[op] = ops.get(op, 0) + 1
        mix = ', '.join(f'{o} {n}' for o, n in sorted(ops.items(), key=lambda x: -x[1])[:12])
        print(f'loop {t:#07x}-{a:#07x}: {len(body)} instructions: {mix}')


if __name__ == '__main__':
    main()
