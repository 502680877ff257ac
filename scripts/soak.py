#!/usr/bin/env python3
"""Soak: long headless and editor runs with graph switches, printing how resident memory (RSS) moves, so that a
leak shows as steady growth. Not run by CI (about 10 minutes on a 2-core lavapipe machine with the defaults).

  usage: scripts/soak.py [--frames 1000] [--editor-frames 500] [--res 48x48] [--editor-res 160x120]
                         [--graphs null_scattering,ghost_restir,baseline] [--scene scenes/default.json]

Headless: ghost-render renders --frames frames of each graph. Editor: ghost-editor under Xvfb renders
--editor-frames frames, switching to the next graph every 50 frames. RSS is read from /proc at each progress line
(ghost-render's "frame N/M", the editor's "graph: NAME (frame N)") and at the end; the growth reported runs from
the mark at 20% of the frames (headless) or at the start of the second round of graphs (editor) to the end, so
that start-up (kernel compiles, pipelines, caches) is left out. A run whose memory is steady grows by well
under 1 MiB per 100 frames; a leak of one frame-sized buffer per frame grows by its size times the frames.
"""
import argparse
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "build", "bin")


def rss_kib(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def descendants(pid):
    """Every process below pid (xvfb-run starts the editor as a grandchild)."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                fields = f.read().rsplit(")", 1)[1].split()
            children.setdefault(int(fields[1]), []).append(int(entry))
        except (OSError, IndexError, ValueError):
            continue
    out, todo = [], [pid]
    while todo:
        p = todo.pop()
        for c in children.get(p, []):
            out.append(c)
            todo.append(c)
    return out


def program_pid(proc, name):
    if os.path.basename(proc.args[0]) == name:
        return proc.pid
    for p in descendants(proc.pid):
        try:
            with open(f"/proc/{p}/comm") as f:
                if f.read().strip() == name[:15]:
                    return p
        except OSError:
            continue
    return None


def soak(label, args, program, frames, progress, from_frame):
    """Runs args, samples the RSS of `program` whenever a log line matching `progress` (its group 1: a frame
    number) appears, and reports the growth from the first mark at or after `from_frame` to the end."""
    print(f"{label}: {' '.join(os.path.relpath(a, ROOT) if a.startswith(ROOT) else a for a in args)}", flush=True)
    log_path = os.path.join(ROOT, "build", "soak", label.split(" (")[0].replace(" ", "_") + ".log")
    os.makedirs(os.path.dirname(log_path), exist_ok=True)
    marks = []  # (frame, KiB) at each progress line
    last = None  # the newest RSS sample
    peak = 0
    start = time.monotonic()
    with open(log_path, "w") as log:
        proc = subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT)
        pid, seen = None, 0
        while proc.poll() is None:
            if pid is None:
                pid = program_pid(proc, program)
            kib = rss_kib(pid) if pid is not None else None
            if kib is not None:
                last, peak = kib, max(peak, kib)
                with open(log_path, errors="replace") as f:
                    lines = f.read().splitlines()
                for line in lines[seen:]:
                    m = re.search(progress, line)
                    if m:
                        marks.append((int(m.group(1)), kib))
                seen = len(lines)
            time.sleep(0.05)
    seconds = time.monotonic() - start
    if proc.returncode != 0:
        print(f"  FAILED with exit code {proc.returncode}; see {log_path}")
        return False
    base = next(((f, kib) for f, kib in marks if f >= from_frame), None)
    if base is None or last is None:
        print(f"  no progress line at or after frame {from_frame} to measure from; see {log_path}")
        return False
    growth_mib = (last - base[1]) / 1024
    span = frames - base[0]
    print(f"  {frames} frames in {seconds:.0f} s; RSS at frame {base[0]} {base[1] / 1024:.1f} MiB, at the end "
          f"{last / 1024:.1f} MiB, peak {peak / 1024:.1f} MiB; growth {growth_mib:+.2f} MiB over {span} frames "
          f"({growth_mib / max(span, 1) * 100:+.3f} MiB per 100 frames)", flush=True)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--frames", type=int, default=1000)
    ap.add_argument("--editor-frames", type=int, default=500)
    ap.add_argument("--res", default="48x48")
    ap.add_argument("--editor-res", default="160x120")
    ap.add_argument("--graphs", default="null_scattering,ghost_restir,baseline")
    ap.add_argument("--scene", default="scenes/default.json")
    ap.add_argument("--skip-headless", action="store_true")
    ap.add_argument("--skip-editor", action="store_true")
    o = ap.parse_args()
    graphs = [g for g in o.graphs.split(",") if g]
    for g in graphs:
        if not os.path.exists(os.path.join(ROOT, "graphs", g + ".json")):
            sys.exit(f"soak: --graphs: no graphs/{g}.json")
    if not os.path.exists(os.path.join(ROOT, o.scene)):
        sys.exit(f"soak: --scene: '{o.scene}' not found")
    ok = True
    if not o.skip_headless:
        for g in graphs:
            ok &= soak(f"headless {g}", [os.path.join(BIN, "ghost-render"), "--graph", f"graphs/{g}.json", "--scene",
                                         o.scene, "--res", o.res, "--frames", str(o.frames), "--out",
                                         os.path.join(ROOT, "build", "soak", "out")], "ghost-render", o.frames,
                       r"^frame (\d+)/", o.frames // 5)
    if not o.skip_editor:
        args = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", os.path.join(BIN, "ghost-editor"), "--scene",
                o.scene, "--res", o.editor_res, "--frames", str(o.editor_frames), "--no-vsync"]
        switches = 0
        for k, frame in enumerate(range(50, o.editor_frames, 50)):
            args += ["--switch-graph", graphs[(k + 1) % len(graphs)], "--at-frame", str(frame)]
            switches += 1
        # From the first switch of the second round through the graphs: every kernel is compiled by then.
        ok &= soak(f"editor ({switches} graph switches)", args, "ghost-editor", o.editor_frames,
                   r"^graph: .* \(frame (\d+)\)", 50 * len(graphs))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
