// Follows one study while it runs, for its own page and for each column of
// two studies side by side: the study's event stream (GET
// /v1/studies/{id}/events), or reading the study every second where the
// server has none. The whole study is read at the start, whenever another
// run has succeeded (the table grows) and at the end.
import * as api from "./api.js";

const kPollMs = 1000;

export class StudyFollower {
  /// on_view(view, how): the whole study just read (how "read"; may be async,
  /// the next poll waits for it), or the last one with an event's progress
  /// merged in (how "event"). on_error(err): a read failed; a 404 ends the
  /// following, anything else is tried again after 3 s.
  constructor(id, { on_view, on_error = () => {} }) {
    this.id = id;
    this.on_view = on_view;
    this.on_error = on_error;
    this.view = null;
    this.timer = null;
    this.source = null;      // the EventSource while one is open
    this.has_events = true;  // false once the server showed it has no event stream
    this.read_succeeded = -1;  // succeeded runs in the last whole read
    this.stopped = false;
    this.reading = false;    // a refresh under way
    this.again = false;      // another asked meanwhile
  }

  /// True while the study is read every second (no event stream: no phase or ETA in it).
  get polling() { return !this.has_events; }

  start() { this.poll(); }

  stop() {
    this.stopped = true;
    clearTimeout(this.timer);
    this.timer = null;
    this.source?.close();
    this.source = null;
  }

  /// Reads the study now where it is polled (after a change asked of it).
  nudge() {
    if (this.stopped || this.source) return;
    clearTimeout(this.timer);
    this.poll();
  }

  async read() {
    const view = await api.json("GET", `/v1/studies/${this.id}`);
    if (this.stopped) return null;
    this.view = view;
    this.read_succeeded = view.succeeded;
    await this.on_view(view, "read");
    return this.stopped ? null : view;
  }

  /// Reads the whole study, and keeps following it while it runs.
  async poll() {
    try {
      const view = await this.read();
      if (!view || view.complete) return;
      if (this.has_events && typeof EventSource === "function") this.follow();
      else this.timer = setTimeout(() => this.poll(), kPollMs);
    } catch (err) {
      if (this.stopped) return;
      this.on_error(err);
      if (err.status !== 404) this.timer = setTimeout(() => this.poll(), 3 * kPollMs);
    }
  }

  follow() {
    if (this.source) return;
    const source = new EventSource(`/v1/studies/${this.id}/events`);
    this.source = source;
    let heard = false;
    source.addEventListener("progress", (e) => {
      heard = true;
      if (this.stopped) return;
      const snap = JSON.parse(e.data);
      this.view = { ...this.view, status: snap.status, complete: snap.complete, succeeded: snap.succeeded,
                    eta_s: snap.eta_s, runs: snap.runs };
      this.on_view(this.view, "event");
      // a run more succeeded: the table and comparisons grow
      if (snap.succeeded !== this.read_succeeded && !snap.complete) this.refresh();
    });
    source.addEventListener("done", () => {
      source.close();
      if (this.source === source) this.source = null;
      if (!this.stopped) this.refresh();
    });
    source.onerror = () => {
      if (heard) return;  // the browser reconnects by itself
      // a server without the event stream: read the study every second instead
      source.close();
      if (this.source === source) this.source = null;
      this.has_events = false;
      if (!this.stopped) this.timer = setTimeout(() => this.poll(), kPollMs);
    };
  }

  /// Reads the whole study once more, without opening another stream; asked
  /// while a read is under way, once more after it.
  async refresh() {
    if (this.reading) { this.again = true; return; }
    this.reading = true;
    do {
      this.again = false;
      try { await this.read(); } catch { /* the next event tries again */ }
    } while (this.again && !this.stopped);
    this.reading = false;
  }
}
