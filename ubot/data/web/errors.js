// Records every JavaScript error in <body data-errors>, for a person and for
// the browser test, from the first script of the page on.
(function () {
  function record(text) {
    var body = document.body;
    var old = body.getAttribute('data-errors') || '';
    body.setAttribute('data-errors', old ? old + ' | ' + text : text);
  }
  window.ubotRecordError = record;
  window.addEventListener('error', function (e) {
    record((e.message || 'error') + (e.lineno ? ' (line ' + e.lineno + ')' : ''));
  });
  window.addEventListener('unhandledrejection', function (e) { record('unhandled rejection: ' + e.reason); });
})();
