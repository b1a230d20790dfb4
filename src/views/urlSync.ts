/** Keep the URL hash in step with the store: decode once at start (and on hashchange), write back debounced. */
import { decodeHash, encodeHash, URL_KEYS } from '../state/schema';
import { onKeys, type Store } from '../state/store';
import { linkState, pinsFromLink } from '../state/intents';
import { debounced } from '../ui/debounce';
import type { Notices } from './notices';

export function reportRejections(notices: Notices, rejected: ReturnType<typeof decodeHash>['rejected']): void {
  for (const r of rejected) {
    notices.push({ key: r.reason === 'unknownKey' ? 'notice.unknownKey' : 'notice.badValue', vars: { key: r.key, value: r.value } });
  }
}

export function mountUrlSync(store: Store, notices: Notices): () => void {
  let written = location.hash;
  const write = () => {
    // the hidden views' pairs as a reader would see them after switching (turned to the current Ω)
    const h = encodeHash(linkState(store.get()));
    if (h !== location.hash) {
      history.replaceState(history.state, '', h);
    }
    written = h;
  };
  const later = debounced(write, 250);
  const off = store.subscribe(onKeys(URL_KEYS, later.poke));
  const onHash = () => {
    if (location.hash === written) return;
    // every link key the new hash leaves out returns to its default: the view is exactly the link's
    const { patch, full, rejected } = decodeHash(location.hash);
    reportRejections(notices, rejected);
    const next = { ...store.get(), ...full };
    store.set({ ...full, pinned: pinsFromLink(patch, next) });
    written = location.hash;
  };
  window.addEventListener('hashchange', onHash);
  return () => { off(); later.cancel(); window.removeEventListener('hashchange', onHash); };
}
