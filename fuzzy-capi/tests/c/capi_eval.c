/*
 * capi_eval: evaluates an FCL rule file on a table through the fuzzy-dsl C API.
 *
 *   capi_eval RULES.fcl TABLE
 *
 * TABLE is fuzzylite's .fld input format: a header line naming the input
 * variables, then one row of numbers per evaluation. The program prints a header
 * with the output names, then one line per row with every output as %.17g
 * ("nan" for NaN), so the caller can compare the values bit for bit.
 *
 * It builds two engines, one with fz_engine_from_file and one with
 * fz_engine_from_str on the same text, evaluates both in lockstep and checks
 * that they agree; it also checks the error paths (NULL handles, bad indices,
 * parse errors and their messages). Any failed check exits 1.
 */
#include "fuzzy_dsl.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_COLUMNS 64
#define MAX_LINE 8192

static int failures = 0;

static void check(int ok, const char *what, int line) {
    if (!ok) {
        fprintf(stderr, "capi_eval.c:%d: check failed: %s (last error: %s)\n", line, what,
                fz_last_error());
        failures++;
    }
}
#define CHECK(cond) check((cond) != 0, #cond, __LINE__)

static char *read_file(const char *path) {
    FILE *f = fopen(path, "rb");
    long size;
    char *text;
    if (f == NULL) return NULL;
    if (fseek(f, 0, SEEK_END) != 0 || (size = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return NULL;
    }
    text = malloc((size_t)size + 1);
    if (text != NULL && fread(text, 1, (size_t)size, f) != (size_t)size) {
        free(text);
        text = NULL;
    }
    if (text != NULL) text[size] = '\0';
    fclose(f);
    return text;
}

/* The error paths: every one must return a code, never crash. */
static void check_errors(FzEngine *engine) {
    double value = 0.0;
    char *message = (char *)1; /* must be overwritten */
    FzEngine *broken;

    CHECK(fz_evaluate(NULL) == FZ_ERR_NULL);
    CHECK(strstr(fz_last_error(), "NULL") != NULL);
    CHECK(fz_set_input(NULL, 0, 1.0) == FZ_ERR_NULL);
    CHECK(fz_get_output(NULL, 0, &value) == FZ_ERR_NULL);
    CHECK(fz_input_index(NULL, "x") == FZ_ERR_NULL);
    CHECK(fz_output_index(NULL, "y") == FZ_ERR_NULL);
    CHECK(fz_input_count(NULL) == FZ_ERR_NULL);
    CHECK(fz_reset(NULL) == FZ_ERR_NULL);
    CHECK(fz_input_name(NULL, 0) == NULL);
    fz_engine_free(NULL);
    fz_string_free(NULL);

    CHECK(fz_set_input(engine, -1, 1.0) == FZ_ERR_INDEX);
    CHECK(fz_set_input(engine, fz_input_count(engine), 1.0) == FZ_ERR_INDEX);
    CHECK(strstr(fz_last_error(), "out of range") != NULL);
    CHECK(fz_get_output(engine, fz_output_count(engine), &value) == FZ_ERR_INDEX);
    CHECK(fz_get_output(engine, 0, NULL) == FZ_ERR_NULL);
    CHECK(fz_output_name(engine, -3) == NULL);
    CHECK(fz_input_index(engine, "no_such_variable") == FZ_ERR_NOT_FOUND);
    CHECK(fz_output_index(engine, NULL) == FZ_ERR_NULL);

    broken = fz_engine_from_str("FUNCTION_BLOCK broken\nVAR_INPUT x : REAL;\n", &message);
    CHECK(broken == NULL);
    CHECK(message != NULL && message != (char *)1);
    if (message != NULL && message != (char *)1) {
        CHECK(strstr(message, "<string>:") != NULL);
        CHECK(strcmp(message, fz_last_error()) == 0);
        fz_string_free(message);
    }
    message = (char *)1;
    CHECK(fz_engine_from_file("/nonexistent/rules.fcl", &message) == NULL);
    CHECK(message != NULL && message != (char *)1 && strstr(message, "cannot read") != NULL);
    if (message != (char *)1) fz_string_free(message);
    /* A NULL error_out is allowed. */
    CHECK(fz_engine_from_str(NULL, NULL) == NULL);
}

static void print_value(double v) {
    if (isnan(v))
        printf("nan");
    else
        printf("%.17g", v);
}

int main(int argc, char **argv) {
    char *message = NULL;
    char *source;
    char line[MAX_LINE];
    int columns[MAX_COLUMNS];
    int n_columns = 0, n_outputs, i, row = 0;
    FzEngine *from_file, *from_str;
    FILE *table;
    char *token;

    if (argc != 3) {
        fprintf(stderr, "usage: capi_eval RULES.fcl TABLE\n");
        return 2;
    }
    from_file = fz_engine_from_file(argv[1], &message);
    if (from_file == NULL) {
        fprintf(stderr, "fz_engine_from_file failed:\n%s\n", message ? message : "(no message)");
        fz_string_free(message);
        return 2;
    }
    CHECK(message == NULL);
    source = read_file(argv[1]);
    CHECK(source != NULL);
    from_str = fz_engine_from_str(source, &message);
    free(source);
    CHECK(from_str != NULL && message == NULL);
    if (from_str == NULL) return 1;

    check_errors(from_file);

    table = fopen(argv[2], "r");
    if (table == NULL || fgets(line, sizeof line, table) == NULL) {
        fprintf(stderr, "cannot read table %s\n", argv[2]);
        return 2;
    }
    for (token = strtok(line, " \t\r\n"); token != NULL; token = strtok(NULL, " \t\r\n")) {
        int index = fz_input_index(from_file, token);
        if (index < 0 || n_columns == MAX_COLUMNS) {
            fprintf(stderr, "bad column %s: %s\n", token, fz_last_error());
            return 2;
        }
        CHECK(fz_input_index(from_str, token) == index);
        CHECK(strcmp(fz_input_name(from_file, index), token) == 0);
        columns[n_columns++] = index;
    }
    CHECK(n_columns == fz_input_count(from_file));

    n_outputs = fz_output_count(from_file);
    CHECK(n_outputs > 0);
    for (i = 0; i < n_outputs; i++) {
        const char *name = fz_output_name(from_file, i);
        CHECK(name != NULL && fz_output_index(from_file, name) == i);
        printf("%s%s", i ? " " : "", name ? name : "?");
    }
    printf("\n");

    while (fgets(line, sizeof line, table) != NULL) {
        int c = 0;
        row++;
        for (token = strtok(line, " \t\r\n"); token != NULL; token = strtok(NULL, " \t\r\n")) {
            double v = strtod(token, NULL);
            if (c >= n_columns) break;
            CHECK(fz_set_input(from_file, columns[c], v) == FZ_OK);
            CHECK(fz_set_input(from_str, columns[c], v) == FZ_OK);
            c++;
        }
        if (c == 0) continue;
        CHECK(c == n_columns);
        CHECK(fz_evaluate(from_file) == FZ_OK);
        CHECK(fz_evaluate(from_str) == FZ_OK);
        for (i = 0; i < n_outputs; i++) {
            double a = 0.0, b = 0.0;
            CHECK(fz_get_output(from_file, i, &a) == FZ_OK);
            CHECK(fz_get_output(from_str, i, &b) == FZ_OK);
            CHECK((isnan(a) && isnan(b)) || memcmp(&a, &b, sizeof a) == 0);
            if (i) printf(" ");
            print_value(a);
        }
        printf("\n");
    }
    fclose(table);

    /* After a reset, outputs read NaN until the next evaluation. */
    {
        double v = 0.0;
        CHECK(fz_reset(from_file) == FZ_OK);
        CHECK(fz_get_output(from_file, 0, &v) == FZ_OK && isnan(v));
    }
    fz_engine_free(from_file);
    fz_engine_free(from_str);
    if (failures) {
        fprintf(stderr, "%d check(s) failed after %d rows\n", failures, row);
        return 1;
    }
    return 0;
}
