//! The reader's limits on untrusted text, and a seeded property test: mutated real model
//! descriptions (the packaged PassiveFoundation and HybridImpedanceController, copied into
//! `tests/data/` from `cargo xtask package`'s FMUs) never make the reader, the rules or the
//! writer panic; every failure is an `Err`.

use hydroarm_fmi2_schema::{check, from_xml, from_xml_limited, interface_guid, to_xml, ParseLimits};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

/// Tracks the peak of the heap bytes that the measuring thread holds (allocated minus
/// freed on that thread) while it measures; other test threads do not count.
struct PeakAllocator;

thread_local! {
    static TRACK: Cell<(bool, isize, isize)> = const { Cell::new((false, 0, 0)) };
}

fn account(delta: isize) {
    // try_with: no accounting while the thread-local is being torn down.
    let _ = TRACK.try_with(|t| {
        let (on, live, peak) = t.get();
        if on {
            t.set((on, live + delta, peak.max(live + delta)));
        }
    });
}

unsafe impl GlobalAlloc for PeakAllocator {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        account(l.size() as isize);
        System.alloc(l)
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        account(-(l.size() as isize));
        System.dealloc(p, l)
    }
    unsafe fn realloc(&self, p: *mut u8, l: Layout, n: usize) -> *mut u8 {
        account(n as isize - l.size() as isize);
        System.realloc(p, l, n)
    }
}

#[global_allocator]
static GLOBAL: PeakAllocator = PeakAllocator;

/// Peak heap bytes that `f` held at once on this thread.
fn peak_during<R>(f: impl FnOnce() -> R) -> (R, usize) {
    TRACK.with(|t| t.set((true, 0, 0)));
    let r = f();
    let (_, _, peak) = TRACK.with(|t| t.replace((false, 0, 0)));
    (r, peak.max(0) as usize)
}

const SEEDS: [&str; 2] = [include_str!("data/PassiveFoundation.xml"), include_str!("data/HybridImpedanceController.xml")];

/// A model description with `n` variables (the first seed's header, then `n` parameters).
fn with_variables(n: usize) -> String {
    let head = &SEEDS[0][..SEEDS[0].find("<ModelVariables>").unwrap()];
    let mut s = String::with_capacity(n * 100 + head.len() + 100);
    s.push_str(head);
    s.push_str("<ModelVariables>\n");
    for i in 0..n {
        s.push_str(&format!("<ScalarVariable name=\"p{i}\" valueReference=\"{i}\" causality=\"parameter\" variability=\"fixed\"><Real start=\"1\"/></ScalarVariable>\n"));
    }
    s.push_str("</ModelVariables>\n<ModelStructure/>\n</fmiModelDescription>\n");
    s
}

#[test]
fn limits_refuse_huge_and_deep_descriptions_quickly_with_bounded_memory() {
    // The seeds parse within the default limits.
    for s in SEEDS {
        from_xml(s).unwrap();
    }
    // 2 million variables (about 230 MB of text): refused by the variable count, in a
    // streaming pass, before the deserializer builds anything. The limit on bytes is lifted
    // here to reach the count check (the default 16 MiB would refuse the text first).
    let t0 = std::time::Instant::now();
    let big = with_variables(2_000_000);
    println!("2,000,000 variables written in {:.3} s", t0.elapsed().as_secs_f64());
    let limits = ParseLimits { max_bytes: usize::MAX, ..ParseLimits::default() };
    let t0 = std::time::Instant::now();
    let (r, peak) = peak_during(|| from_xml_limited(&big, &limits));
    let secs = t0.elapsed().as_secs_f64();
    let e = r.unwrap_err().to_string();
    println!("2,000,000 variables ({} MB of text): refused in {secs:.3} s, peak {peak} heap bytes beyond the text: {e}", big.len() / 1_000_000);
    assert!(e.contains("100000 ScalarVariable"), "{e}");
    assert!(peak < 1 << 20, "the refusal allocated {peak} bytes");
    assert!(secs < 5.0, "{secs} s");
    // The default byte limit refuses the same text by its size, before reading it.
    let e = from_xml(&big).unwrap_err().to_string();
    assert!(e.contains("more than the limit of 16777216 bytes"), "{e}");
    drop(big);
    // 100,000 variables are allowed (the limit itself).
    let at_limit = with_variables(100_000);
    assert_eq!(from_xml(&at_limit).unwrap().model_variables.variables.len(), 100_000);
    let over = with_variables(100_001);
    assert!(from_xml(&over).unwrap_err().to_string().contains("ScalarVariable"));
    // Nesting: 65 levels refused, 64 accepted (an unknown vendor element is skipped).
    let nest = |d: usize| {
        let at = SEEDS[0].find("<ModelVariables>").unwrap();
        // fmiModelDescription is level 1, so d - 1 more levels.
        format!("{}{}{}{}", &SEEDS[0][..at], "<V>".repeat(d - 1), "</V>".repeat(d - 1), &SEEDS[0][at..])
    };
    assert!(from_xml(&nest(64)).is_ok());
    let e = from_xml(&nest(65)).unwrap_err().to_string();
    assert!(e.contains("nested 65 deep") && e.contains("limit of 64"), "{e}");
    let deep = nest(1_000_000);
    let (r, peak) = peak_during(|| from_xml(&deep));
    assert!(r.is_err() && peak < 1 << 20, "a million levels: {peak} bytes");
}

/// xorshift64*: the test's only source of randomness, seeded.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const TOKENS: [&str; 24] = [
    "<", ">", "/>", "\"", "=", "&", "&amp;", "&#0;", "&#xFFFFFFFF;", "<![CDATA[", "]]>", "<!--", "-->", "<?xml", "\u{0}", "\u{feff}",
    "1e999", "-0", "NaN", "-inf", "99999999999999999999", "-1", "0x10", "\u{10FFFF}",
];

/// One to four random edits of `doc`: truncation, byte flips, deleted, duplicated or
/// swapped spans, inserted tokens, deep nesting, attribute values replaced.
fn mutate(rng: &mut Rng, doc: &str) -> String {
    let mut b: Vec<u8> = doc.as_bytes().to_vec();
    for _ in 0..1 + rng.below(4) {
        let n = b.len().max(1);
        match rng.below(8) {
            0 => b.truncate(rng.below(n)),
            1 => {
                for _ in 0..1 + rng.below(8) {
                    let i = rng.below(n);
                    if i < b.len() {
                        b[i] ^= 1 << rng.below(8);
                    }
                }
            }
            2 => {
                let i = rng.below(n);
                let j = (i + rng.below(2000)).min(b.len());
                b.drain(i.min(b.len())..j);
            }
            3 => {
                let i = rng.below(n).min(b.len());
                let j = (i + rng.below(2000)).min(b.len());
                let span = b[i..j].to_vec();
                let at = rng.below(n).min(b.len());
                b.splice(at..at, span);
            }
            4 => {
                let at = rng.below(n).min(b.len());
                let t = TOKENS[rng.below(TOKENS.len())].as_bytes().to_vec();
                b.splice(at..at, t);
            }
            5 => {
                let depth = 1 + rng.below(5000);
                let at = rng.below(n).min(b.len());
                let open = if rng.below(2) == 0 { "<Real>" } else { "<ScalarVariable>" };
                let mut ins = open.repeat(depth).into_bytes();
                if rng.below(2) == 0 {
                    ins.extend(open.replace('<', "</").repeat(depth).into_bytes());
                }
                b.splice(at..at, ins);
            }
            6 => {
                // An attribute value replaced by a token.
                let s = String::from_utf8_lossy(&b).into_owned();
                let quotes: Vec<usize> = s.match_indices("=\"").map(|(i, _)| i + 2).collect();
                if !quotes.is_empty() {
                    let a = quotes[rng.below(quotes.len())];
                    let e = a + s[a..].find('"').unwrap_or(0);
                    let mut t = s[..a].to_string();
                    t.push_str(TOKENS[rng.below(TOKENS.len())]);
                    t.push_str(&s[e..]);
                    b = t.into_bytes();
                }
            }
            _ => {
                let i = rng.below(n).min(b.len());
                let j = (i + rng.below(500)).min(b.len());
                let k = rng.below(n).min(b.len());
                let l = (k + rng.below(500)).min(b.len());
                if j <= k {
                    let (x, y) = (b[i..j].to_vec(), b[k..l].to_vec());
                    b.splice(k..l, x);
                    b.splice(i..j, y);
                }
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

#[test]
fn mutated_real_descriptions_never_panic() {
    let iterations: usize = std::env::var("HYDROARM_FUZZ_ITERATIONS").ok().and_then(|s| s.parse().ok()).unwrap_or(600);
    let seed: u64 = std::env::var("HYDROARM_FUZZ_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(0x6879_6472_6f61_726d);
    let mut rng = Rng(seed);
    let t0 = std::time::Instant::now();
    let (mut parsed, mut refused) = (0usize, 0usize);
    let budget = std::time::Duration::from_secs(4);
    let mut done = 0;
    for i in 0..iterations {
        if i >= 100 && t0.elapsed() > budget {
            break;
        }
        done += 1;
        let doc = mutate(&mut rng, SEEDS[i % SEEDS.len()]);
        let outcome = std::panic::catch_unwind(|| match from_xml(&doc) {
            Ok(md) => {
                // What an importer does next: the rules, and writing it back.
                let _ = check(&md);
                let _ = to_xml(&md).map(|x| from_xml(&x));
                let _ = interface_guid(&md);
                true
            }
            Err(e) => {
                assert!(!e.to_string().is_empty());
                false
            }
        });
        match outcome {
            Ok(true) => parsed += 1,
            Ok(false) => refused += 1,
            Err(_) => {
                let path = std::env::temp_dir().join(format!("hydroarm-fuzz-panic-{seed}-{i}.xml"));
                std::fs::write(&path, &doc).unwrap();
                panic!("iteration {i} (seed {seed}) panicked; the input is in {}", path.display());
            }
        }
    }
    println!("{done} of {iterations} mutated descriptions (seed {seed:#x}, at most 4 s): {parsed} parsed, {refused} refused, no panic, {:.2} s", t0.elapsed().as_secs_f64());
    // The mutations reach both outcomes (a mutator that only breaks the XML tests little).
    assert!(parsed > done / 20 && refused > done / 4, "{parsed} parsed, {refused} refused");
}
