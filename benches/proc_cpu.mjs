// CPU time of a process tree from Linux's /proc: what the browser benchmarks report beside wall
// time, since a shared machine's load inflates wall time far more than CPU time.
import { readFileSync, readdirSync } from 'node:fs';

const TICK_MS = 1000 / 100; // USER_HZ

/** CPU ms (utime + stime) of every descendant of `root` (not `root` itself). */
export function treeCpuMs(root) {
  const stats = readdirSync('/proc').filter((d) => /^\d+$/.test(d)).map((pid) => {
    try {
      const s = readFileSync(`/proc/${pid}/stat`, 'utf8');
      const f = s.slice(s.lastIndexOf(')') + 2).split(' ');
      return { pid: Number(pid), ppid: Number(f[1]), ticks: Number(f[11]) + Number(f[12]) };
    } catch { return null; }
  }).filter(Boolean);
  const inTree = new Set([root]);
  for (let grew = true; grew;) {
    grew = false;
    for (const s of stats) if (!inTree.has(s.pid) && inTree.has(s.ppid)) { inTree.add(s.pid); grew = true; }
  }
  return stats.filter((s) => inTree.has(s.pid) && s.pid !== root).reduce((t, s) => t + s.ticks, 0) * TICK_MS;
}

/** This Node process's pid: Chromium's processes are its descendants. */
export const selfPid = () => Number(readFileSync('/proc/self/stat', 'utf8').split(' ')[0]);
