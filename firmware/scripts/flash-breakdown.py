#!/usr/bin/env python3
"""Sizes of an ELF's functions (llvm-nm -S, v0-demangled) by group, and by which roots reach
them through direct branches in the disassembly (llvm-objdump). Usage:
flash-breakdown.py ELF LABEL=REGEX... ; LIST=LABEL[+LABEL] lists that class's functions."""
import bisect
import collections
import os
import re
import subprocess
import sys

GROUPS = [
    ('controller::standing', 'controller::standing'),
    ('controller::walking', 'controller::walking'),
    ('controller::robot', 'controller::robot'),
    ('controller::biped', 'controller::biped'),
    ('controller::care', 'controller::care, spectrum, dense'),
    ('controller::spectrum', 'controller::care, spectrum, dense'),
    ('controller::dense', 'controller::care, spectrum, dense'),
    ('controller::clf', 'controller::clf'),
    ('controller', 'controller (other)'),
    ('nalgebra', 'nalgebra'),
    ('libm', 'libm'),
    ('control_tick', 'control-tick'),
    ('firmware', 'firmware'),
    ('compiler_builtins', 'compiler_builtins'),
    ('core', 'core'),
    ('cortex_m', 'cortex-m'),
]


def group(name):
    if 'qp_lite::' in name.split(' as ')[0][:40]:
        sizes = re.search(r'<(\d+), (\d+), (\d+)>', name) or re.search(r'::<(\d+)>', name)
        return 'qp-lite ' + ('/'.join(sizes.groups()) if sizes else '(size-free)')
    bare = name.lstrip('<&')
    for prefix, label in GROUPS:
        if bare.startswith(prefix):
            return label
    return 'other'


def main():
    elf, roots = sys.argv[1], sys.argv[2:]
    nm = subprocess.run(['llvm-nm', '-C', '-S', elf], capture_output=True, text=True,
                        check=True).stdout
    funcs = {}
    for line in nm.splitlines():
        parts = line.split(' ', 3)
        if len(parts) == 4 and parts[2] in 'tT':
            funcs[int(parts[0], 16) & ~1] = (parts[3], int(parts[1], 16))
    totals = collections.Counter()
    for name, size in funcs.values():
        totals[group(name)] += size
    print('functions by crate or module (bytes):')
    for label, size in totals.most_common():
        print('  %7d  %s' % (size, label))
    print('  %7d  all functions' % sum(totals.values()))
    if not roots:
        return
    starts = sorted(funcs)

    def owner(address):
        i = bisect.bisect_right(starts, address) - 1
        if i >= 0 and address < starts[i] + max(funcs[starts[i]][1], 1):
            return starts[i]
        return None

    dis = subprocess.run(['llvm-objdump', '-d', '--no-show-raw-insn',
                          '--triple=thumbv7em-none-eabihf', '--mcpu=cortex-m7', elf],
                         capture_output=True, text=True, check=True).stdout
    edges = collections.defaultdict(set)
    branch = re.compile(r'(bl|blx|b|b\.w|b[a-z]{2}|b[a-z]{2}\.w|cbn?z)$')
    for line in dis.splitlines():
        m = re.match(r'\s*([0-9a-f]+):\s+(\S+)\s+(.*)', line)
        if not m or not branch.match(m.group(2)):
            continue
        source = owner(int(m.group(1), 16))
        target = re.search(r'0x([0-9a-f]+)', m.group(3))
        if source is None or target is None:
            continue
        dest = owner(int(target.group(1), 16) & ~1)
        if dest is not None and dest != source:
            edges[source].add(dest)
    reach = {}
    for root in roots:
        label, pattern = root.split('=', 1)
        stack = [a for a, (n, _) in funcs.items() if re.search(pattern, n)]
        seen = set()
        while stack:
            a = stack.pop()
            if a not in seen:
                seen.add(a)
                stack.extend(edges[a])
        reach[label] = seen
    classes = collections.defaultdict(collections.Counter)
    members = collections.defaultdict(list)
    for a, (name, size) in funcs.items():
        key = '+'.join(l for l in reach if a in reach[l]) or '(unreached)'
        classes[key][group(name)] += size
        members[key].append((size, name))
    print('by what reaches them (%s):' % ', '.join(roots))
    for key, counts in sorted(classes.items(), key=lambda kv: -sum(kv[1].values())):
        print('  %7d  reached from %s' % (sum(counts.values()), key))
        for label, size in counts.most_common():
            print('      %7d  %s' % (size, label))
    wanted = os.environ.get('LIST')
    if wanted:
        print('functions reached from %s:' % wanted)
        for size, name in sorted(members.get(wanted, []), reverse=True):
            print('  %6d  %s' % (size, name[:160]))


main()
