// Tiny DOM helpers (no framework: the page is a few panels).
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else if (k === 'class') e.className = v;
    else if (k === 'checked') e.checked = !!v;
    else if (k === 'value') e.value = v;
    else e.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat(Infinity)) {
    if (c === undefined || c === null || c === false) continue;
    e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return e;
}

export function table(headers, rows, attrs = {}) {
  return el(
    'table',
    attrs,
    el('thead', {}, el('tr', {}, headers.map((h) => el('th', {}, h)))),
    el('tbody', {}, rows),
  );
}

export function section(title, attrs = {}, ...children) {
  return el('section', { class: 'panel', ...attrs }, el('h2', {}, title), ...children);
}

export function checkbox(id, label, checked, onchange) {
  const input = el('input', { type: 'checkbox', id, checked, onchange: (e) => onchange(e.target.checked) });
  return el('label', { class: 'check', for: id }, input, ' ', label);
}

/// Distinct, stable colours for names.
export function colourFor(name) {
  let h = 0;
  for (const c of name) h = (h * 31 + c.charCodeAt(0)) >>> 0;
  return `hsl(${h % 360}, 65%, 55%)`;
}
