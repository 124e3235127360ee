// `ubot view`: one gait's replay.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('ubot-data').textContent);
  UbotReplay.attach(data.replays);
  ubotMarkReady(['replay-view']);
})();
