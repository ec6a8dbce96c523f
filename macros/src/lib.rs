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
#[proc_macro_attribute]
pub fn robot_dynamics(args: TokenStream, item: TokenStream) -> TokenStream {
    let item = parse_macro_input!(item as DeriveInput);
    if !matches!(item.data, Data::Struct(_)) {
        let span = item.ident.span();
        return quote_spanned!(span=> ::core::compile_error!("#[robot_dynamics] goes on a struct"); #item)
            .into();
    }
    let Arguments { path: path_literal, runtime_path } = match syn::parse::<Arguments>(args) {
        Ok(arguments) => arguments,
        Err(error) => {
            let error = error.to_compile_error();
            return quote!(#error #item).into();
        }
    };
    match expand(&path_literal, &runtime_path, &item) {
        Ok(tokens) => tokens.into(),
        Err(message) => {
            let span = path_literal.span();
            quote_spanned!(span=> ::core::compile_error!(#message); #item).into()
        }
    }
}

/// `"robot.yaml"` and an optional `crate = "path"`.
struct Arguments {
    /// the robot file as written
    path: LitStr,
    /// the path generated code names the runtime crate by
    runtime_path: String,
}

impl Parse for Arguments {
    fn parse(input: ParseStream<'_>) -> syn::Result<Self> {
        let path = input.parse()?;
        let mut runtime_path = None;
        while !input.is_empty() {
            input.parse::<Token![,]>()?;
            if input.is_empty() {
                break;
            }
            let lookahead = input.lookahead1();
            if !lookahead.peek(Token![crate]) {
                return Err(lookahead.error());
            }
            let key = input.parse::<Token![crate]>()?;
            input.parse::<Token![=]>()?;
            let literal: LitStr = input.parse()?;
            if runtime_path.is_some() {
                return Err(syn::Error::new(key.span, "`crate` is given twice"));
            }
            runtime_path = Some(crate_path(&literal)?);
        }
        let runtime_path =
            runtime_path.unwrap_or_else(|| robodyn_codegen::DEFAULT_RUNTIME_PATH.to_string());
        Ok(Arguments { path, runtime_path })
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
    item: &DeriveInput,
) -> Result<proc_macro2::TokenStream, String> {
    let written = path_literal.value();
    let path = resolve(&written);
    let robot = robodyn_codegen::load(&path, &written).map_err(|e| e.to_string())?;
    let generated =
        robodyn_codegen::GeneratedRobot::with_runtime_path(&robot, &written, runtime_path);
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
    fn bad_crate_arguments_are_errors() {
        let error = |arguments: &str| runtime_path(arguments).expect_err(arguments);
        assert!(error(r#""arm.yaml", crate = "not a path""#).contains("`crate` must be a path"));
        assert!(error(r#""arm.yaml", crate = "robodyn<T>""#).contains("`crate` must be a path"));
        assert!(error(r#""arm.yaml", crate = "a", crate = "b""#).contains("given twice"));
        assert!(error(r#""arm.yaml", krate = "a""#).contains("expected `crate`"));
        assert!(error(r#""arm.yaml", crate = a"#).contains("expected string literal"));
    }
}
