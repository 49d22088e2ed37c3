// What the page's scripts add to the browser's globals: the hooks the end-to-end tests and the
// console use (set by main.js, ui.js and embed.js; production code never reads them), and the
// one WebGPU call boot.js makes (no dependency on @webgpu/types for it).

import type { App } from './pkg/webgpu/veer.js';

declare global {
  interface Window {
    veer?: App;
    veerBuild?: string;
    veerTimeline?: ReturnType<typeof import('./timeline.js').attachTimeline>;
    veerPlanned?: ReturnType<typeof import('./planned.js').attachPlanned>;
    veerExplain?: ReturnType<typeof import('./explain.js').attachExplain>;
    veerIds?: ReturnType<typeof import('./ids.js').attachIds>;
    veerLinkOf?: typeof import('./dom.js').linkOf;
    veerEmbed?: unknown;
    veerExportSvg?: () => Promise<string>;
    veerLoadBusySky?: (seed: number, count: number) => Promise<void>;
  }

  interface Navigator {
    gpu?: { requestAdapter(): Promise<unknown> };
  }
}

export {};
