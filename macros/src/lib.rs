//! `#[robot_dynamics("robot.yaml")]`, re-exported as `robodyn::robot_dynamics`.
//!
//! A thin layer over `robodyn-codegen` (as serde_derive is over its
//! internals): resolve the path, call the generator, turn a failure into one
//! `compile_error!` on the path literal.

extern crate proc_macro;

use proc_macro::TokenStream;
use proc_macro2::Span;
use quote::{quote, quote_spanned};
use std::path::PathBuf;
use std::str::FromStr;
use syn::parse::{Parse, ParseStream};
use syn::{parse_macro_input, Data, DeriveInput, LitStr, Token};

/// Generates dynamics specialised to one robot file.
///
/// ```ignore
/// #[robodyn::robot_dynamics("robots/puma560.yaml")]
/// pub struct Puma560;
/// ```
///
/// The path is relative to the crate's `CARGO_MANIFEST_DIR` (absolute paths
/// work too). The struct is kept as written; the macro adds
/// `impl robodyn::Dynamics<N>`, the inherent constants `DOF` and `NAME`, and
/// an `include_bytes!` of the file so that cargo rebuilds when it changes.
/// A missing file, invalid YAML or invalid physics is a compile error on the
/// path literal carrying the loader's `file:line:col: message`.
///
/// The generated code names the runtime crate `::robodyn`. A crate that
/// renames the dependency, or reaches it through a re-export, says so as
/// with serde's `#[serde(crate = "...")]`:
///
/// ```ignore
/// #[my_robodyn::robot_dynamics("robots/puma560.yaml", crate = "my_robodyn")]
/// pub struct Puma560;
/// ```
///
/// A plain crate name (`my_robodyn`) is used as `::my_robodyn`, like the
/// default; any other path (`crate::deps::robodyn`, `::my_robodyn`) as
/// written.
///
/// A URDF (`.urdf`) loads as `robodyn check` loads it: the chain from the
/// root link to the tip, other movable joints locked at zero. Name the tip
/// when the movable joints branch, the tool link when it is not the tip,
/// and accept a file whose inertias are not physically possible:
///
/// ```ignore
/// #[robodyn::robot_dynamics("panda.urdf", tip = "panda_link8", tool = "panda_hand_tcp")]
/// pub struct Panda;
/// #[robodyn::robot_dynamics("arm.urdf", accept_nonphysical_inertia = true)]
/// pub struct Arm;
/// ```
#[proc_macro_attribute]
pub fn robot_dynamics(args: TokenStream, item: TokenStream) -> TokenStream {
    let item = parse_macro_input!(item as DeriveInput);
    if !matches!(item.data, Data::Struct(_)) {
        let span = item.ident.span();
        return quote_spanned!(span=> ::core::compile_error!("#[robot_dynamics] goes on a struct"); #item)
            .into();
    }
    if item.ident == robodyn_codegen::SCALAR_PARAMETER {
        let span = item.ident.span();
        let message = format!(
            "#[robot_dynamics]: a robot struct cannot be named `{0}`, the generated impls' \
             number type parameter (`impl<{0}: Real> Dynamics<N, {0}>`); rename it",
            robodyn_codegen::SCALAR_PARAMETER
        );
        return quote_spanned!(span=> ::core::compile_error!(#message); #item).into();
    }
    let Arguments { path: path_literal, runtime_path, urdf } = match syn::parse::<Arguments>(args) {
        Ok(arguments) => arguments,
        Err(error) => {
            let error = error.to_compile_error();
            return quote!(#error #item).into();
        }
    };
    match expand(&path_literal, &runtime_path, &urdf, &item) {
        Ok(tokens) => tokens.into(),
        Err(message) => {
            let span = path_literal.span();
            quote_spanned!(span=> ::core::compile_error!(#message); #item).into()
        }
    }
}

/// `"robot.yaml"` and optional `crate = "path"`, `tip = "link"`,
/// `tool = "link"`, `accept_nonphysical_inertia = true`.
struct Arguments {
    /// the robot file as written
    path: LitStr,
    /// the path generated code names the runtime crate by
    runtime_path: String,
    /// a URDF's options
    urdf: robodyn_codegen::UrdfOptions,
}

impl Parse for Arguments {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let path = input.parse()?;
        let mut runtime_path = None;
        let mut urdf = robodyn_codegen::UrdfOptions::default();
        let mut accept_seen = false;
        while !input.is_empty() {
            input.parse::<Token![,]>()?;
            if input.is_empty() {
                break;
            }
            if input.peek(Token![crate]) {
                let key = input.parse::<Token![crate]>()?;
                input.parse::<Token![=]>()?;
                let literal: LitStr = input.parse()?;
                if runtime_path.is_some() {
                    return Err(syn::Error::new(key.span, "`crate` is given twice"));
                }
                runtime_path = Some(crate_path(&literal)?);
                continue;
            }
            let key: syn::Ident = input.parse().map_err(|e| {
                syn::Error::new(
                    e.span(),
                    "expected `crate`, `tip`, `tool` or `accept_nonphysical_inertia`",
                )
            })?;
            input.parse::<Token![=]>()?;
            let twice = || syn::Error::new(key.span(), format!("`{key}` is given twice"));
            match key.to_string().as_str() {
                "tip" | "tool" => {
                    let literal: LitStr = input.parse()?;
                    let slot = if key == "tip" { &mut urdf.tip } else { &mut urdf.tool };
                    if slot.is_some() {
                        return Err(twice());
                    }
                    *slot = Some(literal.value());
                }
                "accept_nonphysical_inertia" => {
                    let literal: syn::LitBool = input.parse()?;
                    if accept_seen {
                        return Err(twice());
                    }
                    accept_seen = true;
                    urdf.accept_nonphysical_inertia = literal.value;
                }
                _ => {
                    return Err(syn::Error::new(
                        key.span(),
                        format!(
                            "unknown argument `{key}`: expected `crate`, `tip`, `tool` or \
                             `accept_nonphysical_inertia`"
                        ),
                    ))
                }
            }
        }
        let runtime_path =
            runtime_path.unwrap_or_else(|| robodyn_codegen::DEFAULT_RUNTIME_PATH.to_string());
        Ok(Arguments { path, runtime_path, urdf })
    }
}

/// The path in `crate = "..."`, a plain crate name made absolute.
fn crate_path(literal: &LitStr) -> syn::Result<String> {
    let path = literal.parse_with(syn::Path::parse_mod_style).map_err(|e| {
        syn::Error::new(literal.span(), format!("`crate` must be a path to the robodyn crate: {e}"))
    })?;
    let segments: Vec<String> = path.segments.iter().map(|s| s.ident.to_string()).collect();
    let keyword = |s: &String| ["crate", "self", "super", "Self"].contains(&s.as_str());
    // A plain crate name is an extern crate, named as the default is.
    let plain_crate_name = segments.len() == 1 && !segments.iter().any(keyword);
    let prefix = if path.leading_colon.is_some() || plain_crate_name { "::" } else { "" };
    Ok(format!("{prefix}{}", segments.join("::")))
}

fn expand(
    path_literal: &LitStr,
    runtime_path: &str,
    urdf: &robodyn_codegen::UrdfOptions,
    item: &DeriveInput,
) -> Result<proc_macro2::TokenStream, String> {
    let written = path_literal.value();
    let path = resolve(&written);
    let robot = robodyn_codegen::load_with(&path, &written, urdf).map_err(|e| e.to_string())?;
    let generated =
        robodyn_codegen::GeneratedRobot::with_runtime_path(&robot, &written, runtime_path)
            .map_err(|e| e.to_string())?;
    let type_name = item.ident.to_string();
    let impls = proc_macro2::TokenStream::from_str(&generated.impl_items(&type_name))
        .map_err(|e| format!("robodyn-codegen produced invalid Rust: {e}"))?;
    let absolute = path.display().to_string();
    let absolute = LitStr::new(&absolute, Span::call_site());
    Ok(quote! {
        #item
        // Makes cargo rebuild this crate when the robot file changes.
        const _: &[u8] = ::core::include_bytes!(#absolute);
        #impls
    })
}

fn resolve(written: &str) -> PathBuf {
    let path = PathBuf::from(written);
    if path.is_absolute() {
        return path;
    }
    match std::env::var_os("CARGO_MANIFEST_DIR") {
        Some(dir) => PathBuf::from(dir).join(path),
        None => path,
    }
}

#[cfg(test)]
mod tests {
    use super::Arguments;

    fn runtime_path(arguments: &str) -> Result<String, String> {
        syn::parse_str::<Arguments>(arguments).map(|a| a.runtime_path).map_err(|e| e.to_string())
    }

    #[test]
    fn crate_argument() {
        assert_eq!(runtime_path(r#""arm.yaml""#).as_deref(), Ok("::robodyn"));
        assert_eq!(runtime_path(r#""arm.yaml","#).as_deref(), Ok("::robodyn"));
        assert_eq!(
            runtime_path(r#""arm.yaml", crate = "my_robodyn""#).as_deref(),
            Ok("::my_robodyn")
        );
        assert_eq!(
            runtime_path(r#""arm.yaml", crate = "::my_robodyn","#).as_deref(),
            Ok("::my_robodyn")
        );
        assert_eq!(
            runtime_path(r#""arm.yaml", crate = "crate::deps::robodyn""#).as_deref(),
            Ok("crate::deps::robodyn")
        );
        assert_eq!(runtime_path(r#""arm.yaml", crate = "self::rd""#).as_deref(), Ok("self::rd"));
        assert_eq!(runtime_path(r#""arm.yaml", crate = "crate""#).as_deref(), Ok("crate"));
    }

    #[test]
    fn urdf_arguments() {
        let urdf =
            |arguments: &str| syn::parse_str::<Arguments>(arguments).map(|a| a.urdf).unwrap();
        let u = urdf(r#""panda.urdf", tip = "panda_link8", tool = "panda_hand_tcp", crate = "rd""#);
        assert_eq!(u.tip.as_deref(), Some("panda_link8"));
        assert_eq!(u.tool.as_deref(), Some("panda_hand_tcp"));
        assert!(!u.accept_nonphysical_inertia);
        assert!(urdf(r#""a.urdf", accept_nonphysical_inertia = true"#).accept_nonphysical_inertia);
    }

    #[test]
    fn bad_crate_arguments_are_errors() {
        let error = |arguments: &str| runtime_path(arguments).expect_err(arguments);
        assert!(error(r#""arm.yaml", crate = "not a path""#).contains("`crate` must be a path"));
        assert!(error(r#""arm.yaml", crate = "robodyn<T>""#).contains("`crate` must be a path"));
        assert!(error(r#""arm.yaml", crate = "a", crate = "b""#).contains("given twice"));
        assert!(error(r#""arm.yaml", krate = "a""#).contains("unknown argument `krate`"));
        assert!(error(r#""arm.urdf", tip = "a", tip = "b""#).contains("given twice"));
        assert!(error(r#""arm.urdf", tip = 3"#).contains("expected string literal"));
        assert!(error(r#""arm.urdf", 3"#).contains("expected `crate`, `tip`"));
        assert!(error(r#""arm.yaml", crate = a"#).contains("expected string literal"));
    }
}
