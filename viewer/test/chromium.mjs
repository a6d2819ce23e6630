// Debian's Chromium, headless, with WebGL drawn by SwiftShader where there is no GPU: the browser
// of the viewer's test and benchmark. MDN_CHROMIUM overrides the path.
import { chromium } from 'playwright-core';

export const chromiumPath = process.env.MDN_CHROMIUM || '/usr/bin/chromium';

export function launchChromium() {
  return chromium.launch({ executablePath: chromiumPath, args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'] });
}
