// What a page shows from one GET, asked again every `ms` while the page is on show; one request
// at a time, so a slow robot is never asked twice at once. A 404 (this process has no such
// thing: no simulator, no GameController link) stops it and says so once.
export class Poll {
  constructor(api, path, ms, { data, missing }) {
    this.api = api;
    this.path = path;
    this.ms = ms;
    this.on = { data, missing };
  }

  start() {
    this.tick();
    this.timer = setInterval(() => this.tick(), this.ms);
  }

  stop() {
    clearInterval(this.timer);
  }

  async tick() {
    if (this.busy) return;
    this.busy = true;
    try {
      this.on.data(await this.api.get(this.path));
    } catch (e) {
      if (e.status === 404) {
        this.stop();
        this.on.missing?.();
      }
    } finally {
      this.busy = false;
    }
  }
}
