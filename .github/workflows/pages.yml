# Publishes the demo and the labs to GitHub Pages on every push to main: the site
# that `npm run build` writes to dist/, built on Debian 12 as the README's commands
# expect (setup installs Debian's emscripten, glm and chromium as root).
# Enable it once under Settings → Pages → Source: GitHub Actions.
name: pages

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

concurrency:
  group: pages
  cancel-in-progress: true

jobs:
  build:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - name: tools the checkout and setup need
        run: apt-get update && apt-get install -y --no-install-recommends ca-certificates git util-linux
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
      - name: npm 11 (Vite needs it)
        run: npm install -g npm@11
      - name: build dist/
        run: npm run build
      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
