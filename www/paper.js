// "Paper figures": the paper's Figs. 3–21 (captions verbatim), each a link to its view, the mode
// and the chart alone (view=, the paper's gains and the page's steps). `sepa figures --paper`
// writes the same figures one file each, on the one joint or motor the caption names
// (src/charts/paper.rs); the page's view shows that chart's panels side by side.

/** [number, mode, view, caption] of each figure, in order. */
export const PAPER_FIGURES = [
  [3, 'parallel', 'response', 'Fig. 3. Angular position of link BD (Normal Parallel Mode)'],
  [4, 'parallel', 'response', 'Fig. 4. Angular position of link AC (Normal Parallel Mode)'],
  [5, 'parallel', 'torque', 'Fig. 5. Control signal of motor A (Normal Parallel Mode)'],
  [6, 'parallel', 'torque', 'Fig. 6. Control signal of motor B (Normal Parallel Mode)'],
  [7, 'redundant', 'response', 'Fig. 7. Angular position of link BD (Redundant Parallel Mode)'],
  [8, 'redundant', 'response', 'Fig. 8. Angular position of link AC (Redundant Parallel Mode)'],
  [9, 'redundant', 'torque', 'Fig. 9. Control signal of motor A (Redundant Parallel Mode)'],
  [10, 'redundant', 'torque', 'Fig. 10. Control signal of Motor B (Redundant Parallel Mode)'],
  [11, 'redundant', 'torque', 'Fig. 11. Control signal of Motor C (Redundant Parallel Mode)'],
  [12, 'serial', 'response', 'Fig. 12. Angular position of links BD and AC (Serial Mode)'],
  [13, 'serial', 'response', 'Fig. 13. Angular position of links DP and CP (Serial Mode)'],
  [14, 'serial', 'torque', 'Fig. 14. Control signal of Motor A and B (Serial Mode)'],
  [15, 'serial', 'torque', 'Fig. 15. Control signal of Motor C (Serial Mode)'],
  [16, 'parallel', 'phase', 'Fig. 16. Phase plane of link BD (Normal Parallel Mode)'],
  [17, 'parallel', 'phase', 'Fig. 17. Phase plane of link AC (Normal Parallel Mode)'],
  [18, 'redundant', 'phase', 'Fig. 18. Phase plane of link BD (Redundant Parallel Mode)'],
  [19, 'redundant', 'phase', 'Fig. 19. Phase plane of link AC (Redundant Parallel Mode)'],
  [20, 'serial', 'phase', 'Fig. 20. Phase plane of link AC and BD (Serial Mode)'],
  [21, 'serial', 'phase', 'Fig. 21. Phase plane of link DP and CP (Serial Mode)'],
];

/** Adds the "Paper figures" list (a <details>) under the presets. */
export function addPaperFigures() {
  const details = document.createElement('details');
  details.id = 'paper-figures';
  const summary = document.createElement('summary');
  summary.textContent = 'Paper figures';
  const list = document.createElement('ul');
  for (const [, mode, name, caption] of PAPER_FIGURES) {
    const item = document.createElement('li');
    const a = document.createElement('a');
    a.href = `?mode=${mode}&view=${name}`;
    a.textContent = caption; // the link's name: the caption, "Fig. 16. Phase plane of link BD (…)"
    item.append(a);
    list.append(item);
  }
  details.append(summary, list);
  document.querySelector('.presets').after(details);
}
