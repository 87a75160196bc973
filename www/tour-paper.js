// The built-in tour (`tour=paper`, the `Start here` button): the paper's argument in six views,
// each a permalink query and a few sentences for a student. The numbers quoted are this model's
// (docs/claims.md; the map's on its default 64 × 64 grid). `open` names a folded group the step
// unfolds beyond those its query sets (folds.js).

const SQUARE = 'q0=0,1.5707963267948966';

export const PAPER_TOUR = {
  title: 'The paper\'s argument',
  steps: [
    {
      title: 'PD\'s overshoot depends on the configuration',
      query: `?mode=serial&controller=pd&${SQUARE}`,
      text: 'Fixed-gain PD (Kp = 9 N·m/rad, Kv = 4.5 N·m·s/rad) moves both joints of the serial SEPA by '
        + 'steps of m = 0.25 to 2 rad. In the table, joint 1 overshoots its target by 14 to 19 % and '
        + 'joint 2 by 0.2 to 6 %: the same gains, different results, because the robot\'s inertia M '
        + 'changes with the angle between its links, d = q2 − q1. The uniformity map further down runs '
        + 'PD from every start configuration d0 and step m: its worst cell overshoots by about 31 %.',
    },
    {
      title: 'Ω and the switching line',
      query: `?mode=serial&controller=npd&steps=1&${SQUARE}`,
      text: 'NPD is PD whose damping is multiplied by Ω = 1 + exp(−k(λ|e| − |q̇|)). In the Phase planes '
        + '(error rate ė against error e) the switching line ė = −λe bounds the shaded region: while a '
        + 'joint approaches no faster than λ|e|, Ω stays near 1 and the joint moves as fast as under PD; '
        + 'when it would come in faster, Ω grows exponentially (the Ω chart has a log scale) and brakes '
        + 'it onto the line, which leads into the target without passing it. Press Play and watch Ω rise '
        + 'as each joint nears its target.',
    },
    {
      title: 'NPD over the map',
      query: `?mode=serial&controller=both&${SQUARE}`,
      text: 'NPD against PD with the same Kp and Kv. The uniformity map now shows one panel per law over '
        + 'every d0 from −π to π and m up to 2 rad: PD\'s worst overshoot is about 31 %, NPD\'s about '
        + '3.2 %, and NPD\'s worst settling time is about 3.9 s against PD\'s 6.6 s. Hover a cell to read '
        + 'it, click it to load that case into the charts. NPD reduces the overshoot over the whole '
        + 'workspace; it does not remove it.',
    },
    {
      title: 'A fair PD: NPD\'s damping at rest',
      query: `?mode=serial&c1=npd&c2=pd&c2.kv=9,9&c2.label=PD%2C%20Kv%C2%B72&${SQUARE}`,
      text: 'Is NPD better only because it damps more? On the target, at rest, Ω = 2: NPD\'s damping there '
        + 'is 2·Kv. This PD has Kv = 9 N·m·s/rad, NPD\'s damping at rest. Its worst overshoot over the map '
        + 'falls to about 2.7 %, even below NPD\'s 3.2 %; but it is slower: in the table joint 1 settles '
        + 'in 2.6 to 2.8 s against NPD\'s 2.0 to 2.3 s, and rises in about 1.6 s against 1.3 s. NPD\'s '
        + 'gain is damping where it is needed: little far from the target, much near it.',
    },
    {
      title: 'The real robot\'s conditions',
      query: `?mode=serial&controller=both&steps=1&${SQUARE}&controlRate=500&delay=1&encoder=4096&velocityFilterHz=50&torqueLimit=20,20,20`,
      text: 'On the robot the law runs in a computer: it reads the encoders (4096 counts a turn) 500 times '
        + 'a second, acts one period late, filters the differenced velocity at 50 Hz, and each motor gives '
        + 'at most 20 N·m. The Real-time controller group, now unfolded, holds these settings. NPD still '
        + 'does not overshoot this 1 rad step and settles a little later (joint 1 in 2.5 s against 2.2 s '
        + 'with the continuous law); PD barely changes. Try a Control rate of 50 Hz, or set Map axis to '
        + 'control rate to see where NPD\'s advantage ends.',
    },
    {
      title: 'Designed gains',
      query: `?mode=serial&controller=pd&${SQUARE}`,
      open: 'design',
      text: 'Which PD gains keep the worst overshoot over the workspace under 1 %? The Gain design panel, '
        + 'opened below the map, searches one law\'s gains for the fastest worst settling time with the '
        + 'worst overshoot bounded. With Law to design pd, set Overshoot bound to 1 and press Design '
        + 'gains: the answer is verified on the map\'s own 64 × 64 grid, names any gain that ends at the '
        + 'edge of its search range, and Apply puts the gains into the PD contender. Then design npd the '
        + 'same way and compare what each law needs.',
    },
  ],
};
