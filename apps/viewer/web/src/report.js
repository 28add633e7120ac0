// Report tab (report.html of `manava demo`): the demo's text sections and the measured timings
// against the thesis's numbers.
import { el, section, table } from './dom.js';

export class ReportView {
  constructor(root, view) {
    const rep = view.report;
    root.classList.add('report');
    if (rep.timings?.length) {
      const max = Math.max(...rep.timings.flatMap((t) => [t.ms, t.thesis_ms ?? 0]));
      const scale = (v) => `${Math.max(1, (300 * v) / max)}px`;
      const rows = rep.timings.map((t) =>
        el('tr', {},
          el('td', {}, t.name),
          el('td', { class: 'bars' },
            el('div', {}, el('span', { class: 'bar', style: `width:${scale(t.ms)}` }), ` ${t.ms.toFixed(1)} ms (manava)`),
            t.thesis_ms != null
              ? el('div', {}, el('span', { class: 'bar thesis', style: `width:${scale(t.thesis_ms)}` }), ` ${t.thesis_ms} ms (thesis${t.thesis_note ? `, ${t.thesis_note}` : ''})`)
              : el('div', { class: 'muted' }, 'no thesis number'))));
      root.append(section('Timings against the thesis', { id: 'timings-panel' }, table(['computation', 'time'], rows, { id: 'timings-table' })));
    }
    for (const s of rep.sections || []) root.append(section(s.title, {}, el('pre', {}, s.text)));
  }
}
