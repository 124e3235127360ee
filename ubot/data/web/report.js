// `ubot report`: the study's plots (Chart.js) and the best gaits' replay.
(function () {
  'use strict';
  var start = performance.now();
  var data = JSON.parse(document.getElementById('ubot-data').textContent);
  var parsed = performance.now();
  var fig = data.figures, exps = fig.experiments;
  var PALETTE = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#bcbd22',
                 '#7f7f7f'];
  function colour(i, alpha) {
    var h = PALETTE[i % PALETTE.length];
    var r = parseInt(h.slice(1, 3), 16), g = parseInt(h.slice(3, 5), 16), b = parseInt(h.slice(5, 7), 16);
    return 'rgba(' + r + ',' + g + ',' + b + ',' + alpha + ')';
  }
  Chart.defaults.animation = false;  // draw at once: the page is ready when the scripts end
  Chart.defaults.maintainAspectRatio = false;
  Chart.defaults.font.size = 12;

  function axis(title, extra) {
    var a = { type: 'linear', title: { display: true, text: title } };
    for (var k in extra) a[k] = extra[k];
    return a;
  }
  function points(ys, x0) {
    var out = [];
    for (var i = 0; i < ys.length; i++) out.push({ x: i + x0, y: ys[i] });
    return out;
  }

  document.getElementById('summary').textContent = exps.length + ' experiment' + (exps.length === 1 ? '' : 's') +
      ': ' + exps.map(function (e) { return e.name + ' (' + e.algorithm + ', ' + e.runs.length + ' runs × ' +
      e.generations + ' generations)'; }).join(', ') + '. Threshold ' + data.threshold + ' m.';

  // Convergence: runs faint, then per experiment its band (low, high filled to low) and mean.
  (function () {
    var sets = [];
    exps.forEach(function (e, i) {
      var faint = Math.max(0.12, Math.min(0.45, 4 / Math.max(1, e.best_so_far.length)));  // few runs: darker
      e.best_so_far.forEach(function (run) {
        sets.push({ data: points(run, 1), borderColor: colour(i, faint), borderWidth: 1, pointRadius: 0,
                    legend: false });
      });
    });
    exps.forEach(function (e, i) {
      var low = e.mean.map(function (m, g) { return m === null || e.band[g] === null ? m : m - e.band[g]; });
      var high = e.mean.map(function (m, g) { return m === null || e.band[g] === null ? m : m + e.band[g]; });
      sets.push({ data: points(low, 1), borderWidth: 0, pointRadius: 0, legend: false });
      sets.push({ data: points(high, 1), borderWidth: 0, pointRadius: 0, backgroundColor: colour(i, 0.22),
                  fill: '-1', legend: false });
      sets.push({ label: e.name + ' (' + e.algorithm + ')', data: points(e.mean, 1), borderColor: colour(i, 1),
                  backgroundColor: colour(i, 1), borderWidth: 2.5, pointRadius: 0 });
    });
    new Chart(document.getElementById('plot-convergence'), {
      type: 'line', data: { datasets: sets },
      options: { parsing: false, normalized: true, spanGaps: true,
                 plugins: { legend: { labels: { filter: function (item, d) {
                   return d.datasets[item.datasetIndex].legend !== false; } } },
                            tooltip: { enabled: false } },
                 // A distance is never negative, whatever the band of few runs says.
                 scales: { x: axis('generation', { min: 1 }), y: axis('best distance so far (m)', { min: 0 }) } } });
  })();

  // Generations to the threshold: the fraction of runs that reached it (ECDF);
  // runs that never did keep the curve below 1 and are counted in the legend.
  (function () {
    var sets = exps.map(function (e, i) {
      var g = e.reach.filter(function (x) { return x !== null; }).sort(function (a, b) { return a - b; });
      var n = e.reach.length, pts = [{ x: 0, y: 0 }];
      g.forEach(function (x, k) { pts.push({ x: x, y: (k + 1) / n }); });
      pts.push({ x: e.generations, y: n ? g.length / n : 0 });
      return { label: e.name + ': ' + g.length + '/' + n + ' reached' + (n - g.length ? ', ' + (n - g.length) +
                      ' never' : ''), data: pts, stepped: 'before', borderColor: colour(i, 1),
               backgroundColor: colour(i, 1), borderWidth: 2, pointRadius: 0 };
    });
    new Chart(document.getElementById('plot-reach'), {
      type: 'line', data: { datasets: sets },
      options: { parsing: false, plugins: { title: { display: true, text: 'runs that reached ' + data.threshold +
                 ' m by generation (ECDF)' } },
                 scales: { x: axis('generation', { min: 0 }), y: axis('fraction of runs', { min: 0, max: 1 }) } } });
  })();

  // Final best per run: a strip per experiment, a bar at its median.
  (function () {
    var sets = [];
    exps.forEach(function (e, i) {
      var pts = e.best.map(function (y, k) { return { x: i + 0.3 * (((k * 0.6180339887) % 1) - 0.5), y: y }; });
      sets.push({ label: e.name, data: pts, backgroundColor: colour(i, 0.6), borderColor: colour(i, 1),
                  pointRadius: 3.5 });
      var m = fig.table.rows[i].best_median;
      if (m !== null) sets.push({ data: [{ x: i, y: m }], pointStyle: 'line', pointRadius: 22, borderWidth: 3,
                                  borderColor: '#222', legend: false });
    });
    new Chart(document.getElementById('plot-final'), {
      type: 'scatter', data: { datasets: sets },
      options: { parsing: false, plugins: { legend: { display: false },
                 title: { display: true, text: 'final best distance per run (bar: median)' } },
                 scales: { x: axis('', { min: -0.5, max: exps.length - 0.5, ticks: { stepSize: 1, autoSkip: false,
                             callback: function (v) { return exps[v] ? exps[v].name : ''; } } }),
                           y: axis('best distance (m)') } } });
  })();

  // The statistics of `ubot stats`.
  (function () {
    var t = fig.table;
    function num(x, d) { return x === null ? 'n/a' : x.toFixed(d); }
    function p(x) { return x === null ? 'n/a' : x < 1e-4 ? x.toExponential(2) : x.toFixed(4); }
    var html = '<table><tr><th>experiment</th><th>algorithm</th><th>runs</th><th>best distance (m), mean ± sd</th>' +
        '<th>median</th><th>reached ' + t.threshold + ' m</th><th>generations, mean (never = budget)</th>' +
        '<th>of reached</th><th>diversity (' + t.space + ', top ' + t.top + ')</th></tr>';
    t.rows.forEach(function (r) {
      html += '<tr><td>' + r.name + '</td><td>' + r.algorithm + '</td><td>' + r.runs + '</td><td>' +
          num(r.best_mean, 4) + ' ± ' + num(r.best_sd, 4) + '</td><td>' + num(r.best_median, 4) + '</td><td>' +
          r.reached + '/' + r.runs + '</td><td>' + num(r.generations_mean, 1) + '</td><td>' +
          num(r.generations_mean_of_reached, 1) + '</td><td>' + num(r.diversity_mean, 4) + '</td></tr>';
    });
    html += '</table>';
    var grids = t.rows.filter(function (r) { return r.coverage_mean !== undefined; });
    if (grids.length) {
      html += '<table><tr><th>experiment (map-elites)</th><th>coverage, mean ± sd</th>' +
          '<th>QD-score (m), mean ± sd</th></tr>';
      grids.forEach(function (r) {
        html += '<tr><td>' + r.name + '</td><td>' + num(r.coverage_mean, 4) + ' ± ' + num(r.coverage_sd, 4) +
            '</td><td>' + num(r.qd_score_mean, 4) + ' ± ' + num(r.qd_score_sd, 4) + '</td></tr>';
      });
      html += '</table><p class="note">The last generation\'s grid: filled cells / cells, and the sum of ' +
          'the elites\' distances.</p>';
    }
    if (t.pairs.length) {
      html += '<table><tr><th>experiment</th><th>other</th><th>Student t p</th><th>Welch t p</th>' +
          '<th>Mann–Whitney U p</th></tr>';
      t.pairs.forEach(function (q) {
        var cls = function (x) { return x !== null && x < 0.05 ? ' class="small"' : ''; };
        html += '<tr><td>' + t.rows[q.a].name + '</td><td>' + t.rows[q.b].name + (q.same_streams ?
            ' (same seed: paired)' : '') + '</td><td' + cls(q.student_p) + '>' + p(q.student_p) + '</td><td' +
            cls(q.welch_p) + '>' + p(q.welch_p) + '</td><td' + cls(q.mann_whitney_p) + '>' + p(q.mann_whitney_p) +
            '</td></tr>';
      });
      html += '</table><p class="note">Two-sided p-values of the final best distances; below 0.05 in red.</p>';
    }
    var el = document.getElementById('stats-table');
    el.innerHTML = html;
  })();

  // Each experiment's results in its behaviour space, coloured by pattern when classified.
  var behaviourIds = [];
  (function () {
    var holder = document.getElementById('behaviour-plots');
    var classified = data.behaviour.some(function (b) { return b.pattern; });
    document.getElementById('behaviour-note').textContent = 'Each run\'s best results (for bsb-pso its novelty ' +
        'archive). Behaviour 3 and 4: the end position; 1 and 2: the first two principal components. ' +
        (classified ? 'Colour: rule pattern (docs/patterns.md); grey: not classified.' :
                      'Colour: the experiment (ubot report --patterns colours by locomotion pattern).');
    data.behaviour.forEach(function (b, i) {
      var div = document.createElement('div'), canvas = document.createElement('canvas');
      div.className = 'plot';
      canvas.id = 'plot-behaviour-' + i;
      div.appendChild(canvas);
      holder.appendChild(div);
      behaviourIds.push(canvas.id);
      var sets = [];
      if (b.pattern) {
        var groups = {};
        b.x.forEach(function (x, k) {
          var name = b.pattern[k] || 'not classified';
          (groups[name] = groups[name] || []).push({ x: x, y: b.y[k] });
        });
        data.patterns.concat(['not classified']).forEach(function (name, j) {
          if (!groups[name]) return;
          var c = name === 'not classified' ? 'rgba(150,150,150,0.35)' : colour(j, 0.75);
          sets.push({ label: name, data: groups[name], backgroundColor: c, borderColor: c, pointRadius: 2.5 });
        });
      } else {
        sets.push({ label: b.name, data: b.x.map(function (x, k) { return { x: x, y: b.y[k] }; }),
                    backgroundColor: colour(i, 0.5), borderColor: colour(i, 0.8), pointRadius: 2.5 });
      }
      new Chart(canvas, {
        type: 'scatter', data: { datasets: sets },
        options: { parsing: false, plugins: { legend: { display: !!b.pattern, position: 'bottom' },
                   title: { display: true, text: b.name + ': behaviour ' + b.behaviour + ', ' + b.projection } },
                   scales: { x: axis(b.axes[0]), y: axis(b.axes[1]) } } });
    });
  })();

  var plotted = performance.now();
  UbotReplay.attach(data.replays);
  // Where the drawing time goes, in ms: for docs/report.md's figures.
  document.body.setAttribute('data-timings', JSON.stringify({
    scripts_start: Math.round(start), parse: Math.round(parsed - start), plots: Math.round(plotted - parsed),
    replay: Math.round(performance.now() - plotted) }));
  ubotMarkReady(['plot-convergence', 'plot-reach', 'plot-final'].concat(behaviourIds).concat(['replay-view']));
})();
