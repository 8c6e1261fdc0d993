// The live stream (GET /api/v1/stream, Server-Sent Events) read with fetch, so the token
// goes in a header and a refused token is told apart from a robot that is gone. It
// reconnects by itself (after a process restart too) and resumes the events it missed.
export class Live {
  // on: {snapshot(s), event(e), status('connected' | 'reconnecting' | 'refused')}
  constructor(api, on, rate = 10) {
    this.api = api;
    this.on = on;
    this.rate = rate;
    this.lastEvent = 0;
    this.retry = 250;
    this.abort = null;
    this.stopped = false;
  }

  start() {
    this.stopped = false;
    this.loop();
  }

  // Connects again now (another run started: its events count from 1).
  restart() {
    this.lastEvent = 0;
    this.retry = 0;
    if (this.abort) this.abort.abort();
  }

  stop() {
    this.stopped = true;
    if (this.abort) this.abort.abort();
  }

  async loop() {
    while (!this.stopped) {
      const ok = await this.once();
      if (ok === 'refused') return;  // a new token is needed: nothing to retry
      if (this.stopped) return;
      this.on.status('reconnecting');
      await new Promise((r) => setTimeout(r, this.retry));
      this.retry = Math.min(Math.max(this.retry * 2, 250), 2000);
    }
  }

  async once() {
    this.abort = new AbortController();
    let res;
    try {
      const since = this.lastEvent ? `&since=${this.lastEvent}` : '';
      res = await fetch(`/api/v1/stream?rate=${this.rate}${since}`, {
        headers: this.api.headers({ Accept: 'text/event-stream' }),
        cache: 'no-store',
        signal: this.abort.signal,
      });
    } catch {
      return 'down';
    }
    if (res.status === 401) {
      this.on.status('refused');
      return 'refused';
    }
    if (!res.ok || !res.body) return 'down';
    this.on.status('connected');
    this.retry = 250;
    const reader = res.body.pipeThrough(new TextDecoderStream()).getReader();
    let buf = '';
    try {
      for (;;) {
        const { value, done } = await reader.read();
        if (done) return 'down';
        buf += value;
        let end;
        while ((end = buf.indexOf('\n\n')) >= 0) {
          this.dispatch(buf.slice(0, end));
          buf = buf.slice(end + 2);
        }
      }
    } catch {
      return 'down';
    }
  }

  dispatch(block) {
    let type = 'message', data = '', id = null;
    for (const line of block.split('\n')) {
      const c = line.indexOf(':');
      if (c <= 0) continue;
      const field = line.slice(0, c), value = line.slice(c + 1).replace(/^ /, '');
      if (field === 'event') type = value;
      else if (field === 'data') data += value;
      else if (field === 'id') id = value;
    }
    if (id !== null) this.lastEvent = Number(id);
    if (!data) return;
    const t0 = performance.now();  // the update's cost counts from the parse
    try {
      const parsed = JSON.parse(data);
      if (type === 'snapshot') this.on.snapshot(parsed, t0);
      else if (type === 'event') this.on.event(parsed);
    } catch (e) {
      console.error(e);  // a page's fault: said, and the stream goes on
    }
  }
}
